#include "core/plugin_loader.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <filesystem>

#include "core/plugin_api.hpp"

namespace trestle {

namespace {

using AbiVersionFn = int (*)();
using RegisterFn = void (*)(Registries*);

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw InputError({}, "plugin '" + path + "': " + what);
}

void* entry_point(void* library, const std::string& path, const char* name) {
  dlerror();  // clear any earlier error so that a null result is told apart from a null symbol
  void* symbol = dlsym(library, name);
  if (!symbol) fail(path, std::string("no entry point ") + name + "(); define it with TRESTLE_PLUGIN() from core/plugin_api.hpp");
  return symbol;
}

}  // namespace

void load_plugin(const std::string& path, Registries& registries) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) fail(path, "no such file");
  const std::string key = fs::canonical(path, ec).string();
  if (std::find(registries.plugins.begin(), registries.plugins.end(), key) != registries.plugins.end()) return;

  // RTLD_LOCAL: a plugin's own symbols cannot clash with another plugin's. Never dlclose'd
  // (see the header).
  void* library = dlopen(key.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!library) fail(path, std::string("not a loadable shared library: ") + dlerror());

  const auto abi_version = reinterpret_cast<AbiVersionFn>(entry_point(library, path, "trestle_plugin_abi_version"));
  const int version = abi_version();
  if (version != TRESTLE_PLUGIN_ABI_VERSION)
    fail(path, "built for plugin ABI version " + std::to_string(version) + ", this Trestle loads version " +
                   std::to_string(TRESTLE_PLUGIN_ABI_VERSION) + "; rebuild the plugin against this Trestle");
  const auto register_plugin = reinterpret_cast<RegisterFn>(entry_point(library, path, "trestle_register_plugin"));

  // Staged, then merged: a plugin that clashes adds nothing, and every name it adds is
  // recorded as its own.
  Registries staged;
  try {
    register_plugin(&staged);
  } catch (const std::exception& e) {
    fail(path, std::string("registration failed: ") + e.what());
  }
  registries.absorb(std::move(staged), key);
  registries.plugins.push_back(key);
}

}  // namespace trestle
