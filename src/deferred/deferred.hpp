#pragma once
// Libraries loaded on first use. RDF/XML parsing (raptor2, which brings curl, gnutls, ICU and
// some 40 other shared libraries) and the Groot2 monitor (libzmq) are rarely needed, yet linking
// them made every `airet` start-up pay for loading and relocating them. The functions Airet calls
// are defined here instead: the first call opens the real library with dlopen and every call
// forwards to its function. docs/library.md, "Start-up".
#include <dlfcn.h>

#include <string>

#include "airet/error.hpp"

namespace airet::deferred {

// The handle of `soname` (opened once; throws airet::Error naming the package when missing).
inline void* open_library(const char* soname, const char* feature, const char* package) {
  void* handle = ::dlopen(soname, RTLD_NOW | RTLD_GLOBAL);
  if (handle == nullptr) {
    const char* why = ::dlerror();
    throw airet::Error(std::string(feature) + " needs " + soname + " (Debian package " + package +
                           "): " + (why ? why : "cannot be loaded"),
                       "io");
  }
  return handle;
}

// The real `name` in `handle`, as a pointer of the type of the declaration `F`.
template <class F>
F* symbol(void* handle, const char* name) {
  void* address = ::dlsym(handle, name);
  if (address == nullptr) throw airet::Error(std::string("the loaded library lacks ") + name, "io");
  return reinterpret_cast<F*>(address);
}

}  // namespace airet::deferred
