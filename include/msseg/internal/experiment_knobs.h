// TEMPORARY: experiment switches read from the environment; removed before landing.
#ifndef MSSEG_INTERNAL_EXPERIMENT_KNOBS_H
#define MSSEG_INTERNAL_EXPERIMENT_KNOBS_H
#include <cstdlib>
#include <string>
namespace msseg {
namespace internal {
inline double knob(const char *name, double fallback) {
  const char *v = std::getenv(name);
  return v && *v ? std::atof(v) : fallback;
}
} // namespace internal
} // namespace msseg
#endif
