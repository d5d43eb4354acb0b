// core: a setting declared once. Each user-facing field of a Def (PpoDef, LcfDef, TrainDef,
// AttackDef, EnvDef, VehicleDef) is one row of an X-macro beside its struct: field, type, default,
// key (the CLI flag --key and the INI key), Python keyword, unit, range and a one-line help. The
// struct's fields and defaults, the CLI flags and their help, the INI keys (and so the stored
// config_ini and resume's comparison), the Python keywords and the range checks all come from that
// row (MuJoCo's X-macro habit; Box2D's one default per field). No surface keeps its own list.
//
//   #define STARLING_FOO_SETTINGS(X)
//     X(rate, double, 0.5, "foo-rate", "rate", "1/s", Range::open_closed(0, 1), "what it does")
//   struct FooDef { STARLING_SETTINGS(STARLING_FOO_SETTINGS) void validate(...) const; };
//
// Every range check throws one message format: "<name> must be <range>, got <value>", where
// <name> is how the caller's surface spells the setting (--foo-rate, rate, foo-rate).
#pragma once

#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>

namespace starling {

// The values a numeric setting may take: an interval, each end open or closed (infinite ends are
// open), always finite, optionally one extra value outside it meaning "off" (0 for a clip that
// can be switched off). Bools and choices have no range (Range::any()).
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = true, hi_open = true;
  bool has_off = false;
  double off = 0;
  const char* off_means = "off";  // what the extra value means, as help and messages say it
  bool numeric = true;
  bool is_switch = false;  // a bool given as a bare flag (--name, no value); false when absent

  static constexpr Range any() { Range r; r.numeric = false; return r; }
  static constexpr Range flag() { Range r; r.numeric = false; r.is_switch = true; return r; }
  static constexpr Range finite() { return Range{}; }
  static constexpr Range closed(double lo, double hi) { return make(lo, false, hi, false); }
  static constexpr Range open(double lo, double hi) { return make(lo, true, hi, true); }
  static constexpr Range open_closed(double lo, double hi) { return make(lo, true, hi, false); }
  static constexpr Range at_least(double lo) { return make(lo, false, std::numeric_limits<double>::infinity(), true); }
  static constexpr Range above(double lo) { return make(lo, true, std::numeric_limits<double>::infinity(), true); }
  // The same range, plus `value` (outside it) meaning "off".
  constexpr Range or_off(double value, const char* means = "off") const {
    Range r = *this;
    r.has_off = true, r.off = value, r.off_means = means;
    return r;
  }

  // Whether v is allowed (NaN and infinities never are).
  bool holds(double v) const;
  // "in (0, 1]", "in 1..1000", "at least 2", "a finite number >= 0", "0 (off) or in (0, 2]".
  std::string text(bool integer) const;

 private:
  static constexpr Range make(double lo, bool lo_open, double hi, bool hi_open) {
    Range r;
    r.lo = lo, r.hi = hi, r.lo_open = lo_open, r.hi_open = hi_open;
    return r;
  }
};

// One row of a Def's table, as the surfaces see it.
struct SettingInfo {
  std::string_view key;     // CLI flag (--key) and INI key
  std::string_view python;  // Python keyword argument ("" = not offered in Python)
  std::string_view unit;    // "m", "m/s^2", "env steps"; "" = dimensionless
  Range range;
  std::string_view help;    // one line, without the range, the unit or the default
  std::string_view type;    // the C++ type's name: double, int, std::int64_t, std::uint64_t, bool
  bool integer() const { return type != "double"; }
};

// How a surface spells a setting in its messages.
using SettingNamer = std::string (*)(const SettingInfo&);
std::string setting_key(const SettingInfo& s);     // "lr"
std::string setting_flag(const SettingInfo& s);    // "--lr"
std::string setting_python(const SettingInfo& s);  // "lr" (the Python keyword)

// The value as a message shows it: integers exactly, doubles in the shortest text that rereads.
std::string setting_value_text(double v, bool integer);

// InputError "<name(s)> must be <range>, got <value>" unless the range holds value.
void check_setting(const SettingInfo& s, double value, SettingNamer name);

// Every row of a Def (visited through Def::visit_settings) against its range.
template <class Def>
void check_settings(const Def& def, SettingNamer name) {
  Def::visit_settings(def, [&](const SettingInfo& s, const auto& value) {
    using T = std::decay_t<decltype(value)>;
    if constexpr (!std::is_same_v<T, bool>) check_setting(s, static_cast<double>(value), name);
  });
}

// The row of `key` in Def's table, for messages that name a setting a row's own check cannot
// (one setting against another, or against the scenario). std::logic_error for an unknown key.
template <class Def>
SettingInfo setting_row(std::string_view key) {
  SettingInfo found{};
  bool seen = false;
  Def::visit_settings(Def{}, [&](const SettingInfo& s, const auto&) {
    if (s.key == key) found = s, seen = true;
  });
  if (!seen) throw std::logic_error("no setting '" + std::string(key) + "' in its Def's table");
  return found;
}

// The help text of a row: its help, then its range and unit ("Adam learning rate (in (0, 1])").
std::string setting_help(const SettingInfo& s);

}  // namespace starling

// X-macro plumbing. A row: X(field, type, default, key, python, unit, range, help).
#define STARLING_SETTING_FIELD(field, type, def, key, py, unit, range, help) type field = def;
#define STARLING_SETTING_VISIT(field, type, def, key, py, unit, range, help)                                  \
  f(::starling::SettingInfo{key, py, unit, ::starling::Range::range, help, #type}, d.field);
// Inside a struct: the fields with their defaults, and
//   template <class D, class F> static void visit_settings(D&& d, F&& f)
// which calls f(const SettingInfo&, field&) for every row, in order (D may be const).
#define STARLING_SETTINGS(LIST)                                                                                 \
  LIST(STARLING_SETTING_FIELD)                                                                                \
  template <class D, class F>                                                                                 \
  static void visit_settings(D&& d, F&& f) {                                                                 \
    LIST(STARLING_SETTING_VISIT)                                                                              \
  }
