#include "arcid/fitters/solver_logging.hpp"

#include <glog/logging.h>

#include <cstdlib>

namespace arcid {

void quiet_solver_warnings() {
  if (std::getenv("GLOG_minloglevel") == nullptr) FLAGS_minloglevel = google::GLOG_ERROR;
}

}  // namespace arcid
