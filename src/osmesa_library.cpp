// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#include "osmesa_library.h"

#include <dlfcn.h>

#include <stdexcept>
#include <string>

namespace msseg_tool {

namespace {

Osmesa_library load_osmesa() {
  void *handle = dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr)
    handle = dlopen("libOSMesa.so", RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr)
    throw std::runtime_error(std::string("cannot load libOSMesa for rendering (Debian package "
                                         "libosmesa6): ") +
                             dlerror());
  Osmesa_library library;
#define MSSEG_OSMESA_LOAD(name)                                                                    \
  library.name = reinterpret_cast<decltype(library.name)>(dlsym(handle, #name));                   \
  if (library.name == nullptr)                                                                     \
    throw std::runtime_error("libOSMesa has no " #name);
  MSSEG_OSMESA_FUNCTIONS(MSSEG_OSMESA_LOAD)
#undef MSSEG_OSMESA_LOAD
  return library; // the handle stays open: the functions live in it
}

} // namespace

const Osmesa_library &osmesa() {
  static const Osmesa_library library = load_osmesa();
  return library;
}

} // namespace msseg_tool
