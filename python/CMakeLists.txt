# placeholder until the Python bindings land
