#include "apps/command_registry.hpp"

namespace dronebee::apps {

std::vector<Command>& commandRegistry() {
  static std::vector<Command> registry;  // function-local: safe across static-init order
  return registry;
}

}  // namespace dronebee::apps
