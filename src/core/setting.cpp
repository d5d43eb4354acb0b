#include "core/setting.hpp"

#include "core/errors.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace starling {

bool Range::holds(double v) const {
  if (!numeric) return true;
  if (!std::isfinite(v)) return false;
  if (has_off && v == off) return true;
  const bool above_lo = lo_open ? v > lo : v >= lo;
  const bool below_hi = hi_open ? v < hi : v <= hi;
  return above_lo && below_hi;
}

std::string setting_value_text(double v, bool integer) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  if (integer && std::fabs(v) < 9.007199254740992e15) return std::to_string(static_cast<long long>(v));
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  if (res.ec != std::errc()) throw std::logic_error("cannot render a setting's value");
  return std::string(buf, res.ptr);
}

std::string Range::text(bool integer) const {
  if (!numeric) return "any value";
  const auto num = [&](double v) { return setting_value_text(v, integer); };
  const bool lo_inf = std::isinf(lo), hi_inf = std::isinf(hi);
  std::string body;
  if (lo_inf && hi_inf) {
    body = integer ? "an integer" : "a finite number";
  } else if (hi_inf) {
    // An integer above k is at least k + 1.
    if (integer) body = "at least " + num(lo_open ? lo + 1 : lo);
    else body = std::string("a finite number ") + (lo_open ? "> " : ">= ") + num(lo);
  } else if (lo_inf) {
    if (integer) body = "at most " + num(hi_open ? hi - 1 : hi);
    else body = std::string("a number ") + (hi_open ? "< " : "<= ") + num(hi);
  } else if (integer) {
    body = "in " + num(lo_open ? lo + 1 : lo) + ".." + num(hi_open ? hi - 1 : hi);
  } else {
    body = std::string("in ") + (lo_open ? "(" : "[") + num(lo) + ", " + num(hi) + (hi_open ? ")" : "]");
  }
  if (has_off) return num(off) + " (" + off_means + ") or " + body;
  return body;
}

std::string setting_key(const SettingInfo& s) { return std::string(s.key); }
std::string setting_flag(const SettingInfo& s) { return "--" + std::string(s.key); }
std::string setting_python(const SettingInfo& s) { return std::string(s.python.empty() ? s.key : s.python); }

void check_setting(const SettingInfo& s, double value, SettingNamer name) {
  if (s.range.holds(value)) return;
  throw InputError(name(s) + " must be " + s.range.text(s.integer()) + ", got " + setting_value_text(value, s.integer()));
}

std::string setting_help(const SettingInfo& s) {
  std::string out(s.help);
  if (s.range.numeric && s.type != "bool") {
    out += " (" + s.range.text(s.integer());
    if (!s.unit.empty()) out += "; " + std::string(s.unit);
    out += ")";
  } else if (!s.unit.empty()) {
    out += " (" + std::string(s.unit) + ")";
  }
  return out;
}

}  // namespace starling
