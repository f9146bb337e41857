#include <safegym/info.h>

#include <stdexcept>

namespace safegym {

bool Info::has(const std::string& name) const {
  for (const auto& known : *names_) {
    if (known == name) return true;
  }
  return false;
}

double Info::get(const std::string& name) const {
  for (std::size_t i = 0; i < names_->size(); ++i) {
    if ((*names_)[i] == name) return values_[i];
  }
  std::string valid;
  for (const auto& known : *names_) valid += (valid.empty() ? "" : ", ") + known;
  throw std::out_of_range("info has no entry '" + name + "'; entries: " + valid);
}

}  // namespace safegym
