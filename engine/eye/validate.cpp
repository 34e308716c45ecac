#include "eye/validate.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "core/error.h"

namespace eyesim::eye {

std::string formatNumber(double value) {
    if (std::isnan(value)) return "nan";
    if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.4f", value);
    std::string s(buf);
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
    if (s == "-0") s = "0";
    return s;
}

void checkRange(std::string_view name, double value, double lo, double hi, std::string_view unit) {
    if (!std::isfinite(value)) {
        throw InputError(std::string(name) + ": " + formatNumber(value) + " is not a finite number (valid: " +
                         formatNumber(lo) + "–" + formatNumber(hi) + std::string(unit) + ")");
    }
    if (value < lo || value > hi) {
        throw InputError(std::string(name) + ": " + formatNumber(value) + " is outside " + formatNumber(lo) + "–" +
                         formatNumber(hi) + std::string(unit));
    }
}

void checkPositive(std::string_view name, double value, std::string_view unit) {
    if (!std::isfinite(value)) {
        throw InputError(std::string(name) + ": " + formatNumber(value) +
                         " is not a finite number (valid: greater than 0" + std::string(unit) + ")");
    }
    if (value <= 0.0) {
        throw InputError(std::string(name) + ": " + formatNumber(value) + " must be greater than 0" +
                         std::string(unit));
    }
}

} // namespace eyesim::eye
