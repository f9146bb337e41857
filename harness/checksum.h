// The integrity check of the files safegym writes for itself (checkpoints, run records): 64-bit FNV-1a. Every
// step is a bijection of the running state, so any single changed byte, and any truncation, changes the sum; it
// is a guard against damaged files (a bit flip, a partial copy), not against deliberate forgery.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace safegym::harness {

std::uint64_t fnv1a64(std::string_view bytes);

// "fnv1a64:" and 16 lowercase hex digits: how records store the sum.
std::string checksum_text(std::string_view bytes);

}  // namespace safegym::harness
