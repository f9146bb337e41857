# Internal helpers shared by the core (VectorEnv) and the baselines (parallel network updates): the worker pool and
# its spin-wait. Static and never installed; it includes nothing of ours.
add_library(safegym_common STATIC worker_pool.cc)
set_target_properties(safegym_common PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(safegym_common PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(safegym_common PUBLIC Threads::Threads)
