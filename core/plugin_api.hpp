#pragma once
// The plugin ABI. A plugin is a shared library that exports two C functions:
//
//   int  trestle_plugin_abi_version(void);                  returns TRESTLE_PLUGIN_ABI_VERSION
//   void trestle_register_plugin(trestle::Registries* r);   adds the plugin's classes to *r
//
// C linkage gives the loader fixed symbol names to look up; the arguments are still C++
// objects, so a plugin must be built with the same compiler family and against the Trestle
// headers of the version that loads it. The loader checks the ABI version before it calls
// anything else and refuses a mismatch. Write TRESTLE_PLUGIN(my_register_function) once in
// the plugin instead of spelling out the two functions.

#include "core/registries.hpp"

// Raised whenever a type a plugin sees (Registries, Registry, ElementType, ModelItemType,
// Element, Model, Schema, ItemInput, IntegratorPreset, OutputWriterType, and the VBI plugin's
// vehicle types and coupling schemes) changes layout or virtual functions. 4: Registries gained
// the output writers, the integrator presets and the extension registries (coupling schemes).
// 5: Registries gained the commands. 6: Registries gained the result writers, OutputWriter
// reports_status(). 7: the VBI Contact gained its rows in the bridge's unknowns, and
// BridgeSubsystem prepare_rows, prepare_obs and contact_value (what a coupling scheme sees).
// 8: AnalysisSetup gained the study case's assembled matrices; HistoryRecorder keeps its rows
// as HistoryRows (one block of memory). 9: Element gained vertical_rows (a wheel's rows).
#define TRESTLE_PLUGIN_ABI_VERSION 9

#define TRESTLE_PLUGIN_EXPORT extern "C" __attribute__((visibility("default")))

// Defines the two entry points; `register_function` is a void(trestle::Registries&). The
// registries it is given are a staging set the loader merges into the program's, recording
// the plugin's file as the owner of every name (so clashes name both plugins).
#define TRESTLE_PLUGIN(register_function)                                                      \
  TRESTLE_PLUGIN_EXPORT int trestle_plugin_abi_version() { return TRESTLE_PLUGIN_ABI_VERSION; } \
  TRESTLE_PLUGIN_EXPORT void trestle_register_plugin(trestle::Registries* registries) {         \
    register_function(*registries);                                                             \
  }
