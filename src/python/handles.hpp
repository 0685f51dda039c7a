#pragma once
// Objects shared between the bindings. The rooms have no locking inside, and long calls release
// the GIL, so each knowledge base carries the mutex that every call on it (or on a reasoner over
// it) holds.
#include <memory>
#include <mutex>
#include <utility>

#include <pybind11/pybind11.h>

#include "airet/knowledge/knowledge_base.hpp"

namespace airet::python {

struct KnowledgeHandle {
  knowledge::KnowledgeBase kb;
  std::mutex mutex;
};
using KnowledgeHandlePtr = std::shared_ptr<KnowledgeHandle>;

// Runs fn with the GIL released and the knowledge base locked (for calls that take more than a
// few microseconds: loading, fsync'd updates, reasoning). fn must not touch Python objects.
template <class F>
auto without_gil(std::mutex& mutex, F&& fn) {
  pybind11::gil_scoped_release release;
  std::lock_guard lock(mutex);
  return std::forward<F>(fn)();
}

// Runs fn with the knowledge base locked (short calls keep the GIL).
template <class F>
auto locked(std::mutex& mutex, F&& fn) {
  std::lock_guard lock(mutex);
  return std::forward<F>(fn)();
}

}  // namespace airet::python
