// core: exception_text (errors.hpp).
#include "core/errors.hpp"

#include <cxxabi.h>

#include <cstdlib>
#include <memory>
#include <typeinfo>

namespace starling {

std::string exception_text(const std::exception& e) {
  if (dynamic_cast<const InputError*>(&e) || dynamic_cast<const SimulationError*>(&e)) return e.what();
  const char* mangled = typeid(e).name();
  int status = 0;
  const std::unique_ptr<char, void (*)(void*)> demangled(abi::__cxa_demangle(mangled, nullptr, nullptr, &status),
                                                           std::free);
  const std::string type = status == 0 && demangled ? demangled.get() : mangled;
  const std::string what = e.what();
  return what.empty() || what == type ? type : type + ": " + what;
}

}  // namespace starling
