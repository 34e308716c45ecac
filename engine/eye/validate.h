// Range checks for user input: each throws eyesim::InputError naming the flag or JSON path, the
// value and the valid range, e.g. "--axis: 270 is outside 0–180". NaN and infinities are refused.
#pragma once

#include <string>
#include <string_view>

namespace eyesim::eye {

// lo ≤ value ≤ hi; `unit` is appended to the range (" D", " mm", "").
void checkRange(std::string_view name, double value, double lo, double hi, std::string_view unit);
// value > 0 (and finite).
void checkPositive(std::string_view name, double value, std::string_view unit);
// A number as users write it: up to 4 significant decimals, no trailing zeros ("270", "-0.75").
[[nodiscard]] std::string formatNumber(double value);

} // namespace eyesim::eye
