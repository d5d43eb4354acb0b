// learn: the checks of PpoDef and LcfDef: every row's range (core/setting.hpp), then what a row
// cannot say on its own. No LibTorch here.
#include "learn/settings.hpp"

#include "core/errors.hpp"

namespace starling::learn {

void PpoDef::validate(SettingNamer name) const {
  check_settings(*this, name);
  // The dual clip bounds a negative-advantage ratio from above; at or below 1 + clip it would cut
  // into the clipped region itself.
  if (dual_clip != 0.0 && !(dual_clip > 1.0 + clip)) {
    throw InputError(name(setting_row<PpoDef>("dual-clip")) + " must be 0 (off) or above 1 + " + name(setting_row<PpoDef>("clip")) + " = " +
                     setting_value_text(1.0 + clip, false) + ", got " + setting_value_text(dual_clip, false));
  }
}

void LcfDef::validate(SettingNamer name) const { check_settings(*this, name); }

}  // namespace starling::learn
