#pragma once
// How the harvesting leaves are registered: each leaf class T has
//   static constexpr const char* kDescription;        // what Groot2 and `tree models` show
//   static constexpr ServiceSet kServices; // the services it needs
//   static bt::PortsList providedPorts();
//   T(const std::string& name, bt::NodeConfig config, const services::MissionServices& services);
// The builder copies the MissionServices bundle (pointers) into every instance.
#include <memory>
#include <string>
#include <utility>

#include "bt_core/factory.hpp"
#include "leaf_support/logged_services.hpp"

namespace dronebee::leaf_support {

/// One registered harvesting leaf: its ID and the services it needs.
struct LeafSpec {
  std::string id;
  ServiceSet services = 0;
};

template <class T>
LeafSpec registerLeaf(bt::BehaviorTreeFactory& factory, const std::string& id,
                      const services::MissionServices& services) {
  bt::NodeManifest m;
  m.id = id;
  m.kind = T::kKind;
  m.ports = T::providedPorts();
  m.description = T::kDescription;
  factory.registerBuilder(std::move(m), [services](const std::string& name, bt::NodeConfig config) {
    return std::make_unique<T>(name, std::move(config), services);
  });
  return {id, T::kServices};
}

}  // namespace dronebee::leaf_support
