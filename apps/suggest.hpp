#pragma once
// "did you mean": the nearest of a set of names to a mistyped one (config/suggest.hpp, which the
// config reader shares for unknown keys).
#include "config/suggest.hpp"

namespace dronebee::apps {

using config::editDistance;
using config::nearestName;

}  // namespace dronebee::apps
