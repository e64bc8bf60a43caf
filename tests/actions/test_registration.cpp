// registerHarvestNodes: every leaf registered, a missing service fails the build with the leaf's
// name and file:line, the registered models agree with trees/harvest_nodes.xml (so they cannot
// drift), the mission tree builds on the leaves, and service calls are logged.
#include <tinyxml2.h>

#include <map>
#include <set>

#include "bt_core/model_export.hpp"
#include "bt_core/type_info.hpp"
#include "tests/mocks/leaf_test_fixture.hpp"

namespace dronebee::testing {
namespace {

using ::testing::HasSubstr;

const std::string kSource = DRONEBEE_SOURCE_DIR;

class Registration : public LeafTest {};

TEST_F(Registration, RegistersEveryHarvestingLeafWithTheServicesItNeeds) {
  bt::BehaviorTreeFactory f;
  const auto specs = runtime::registerHarvestNodesWithSpecs(f, services::MissionServices{});
  std::set<std::string> ids;
  for (const auto& s : specs) {
    ids.insert(s.id);
    EXPECT_NE(s.services, 0u) << s.id;
    EXPECT_NE(f.manifest(s.id), nullptr) << s.id;
  }
  for (const char* id :
       {"ArmMotors",          "TakeOff",     "Hover",         "DetectFruit", "SelectTarget", "OpenGripper",
        "PreshapeJaw",        "VisualServo", "Grasp",         "Retreat",     "Deliver",      "Release",
        "ReturnToHover",      "Land",        "Disarm",        "MarkTarget",  "HoldStandoff", "NextViewpoint",
        "IsHoverStable",      "HasTarget",   "TargetReached", "IsGrasped",   "BatteryAbove", "KillSwitchReleased",
        "LocalizationHealthy"})
    EXPECT_TRUE(ids.count(id)) << id;
  EXPECT_EQ(ids.size(), 25u);
}

TEST_F(Registration, EveryAsynchronousLeafHasATimeoutAndEveryPortADescription) {
  for (const auto& m : factory.manifests()) {
    if (m.builtin) continue;
    const bool sync = m.kind == bt::NodeKind::Condition || m.id == "MarkTarget" || m.id == "NextViewpoint";
    EXPECT_EQ(m.findPort("timeout") != nullptr, !sync) << m.id;
    EXPECT_FALSE(m.description.empty()) << m.id;
    for (const auto& p : m.ports) EXPECT_FALSE(p.description.empty()) << m.id << "." << p.name;
  }
}

TEST_F(Registration, ALeafWhoseServiceIsMissingFailsTheBuildNamingTheLeafTheServiceAndTheLine) {
  services::MissionServices partial = services;
  partial.gripper = nullptr;
  partial.perception = nullptr;
  bt::BehaviorTreeFactory f;
  runtime::registerHarvestNodes(f, partial);
  // Leaves that do not need the missing services still build.
  EXPECT_NO_THROW(f.createTreeFromText(wrap("<Sequence><TakeOff/><Land/></Sequence>")));
  try {
    f.createTreeFromText(wrap("<Sequence>\n<TakeOff/>\n<VisualServo target=\"1\"/></Sequence>"));
    FAIL() << "built without perception";
  } catch (const bt::BuildError& e) {
    const std::string what = e.what();
    EXPECT_THAT(what, HasSubstr(":3"));
    EXPECT_THAT(what, HasSubstr("VisualServo"));
    EXPECT_THAT(what, HasSubstr("fruit perception (MissionServices::perception)"));
    EXPECT_THAT(what, ::testing::Not(HasSubstr("flight")));
  }
  try {
    f.createTreeFromText(wrap("<IsGrasped/>"));
    FAIL() << "built without gripper";
  } catch (const bt::BuildError& e) {
    EXPECT_THAT(e.what(), HasSubstr("IsGrasped needs gripper (MissionServices::gripper)"));
  }
}

TEST_F(Registration, TheMissionTreeBuildsOnTheRegisteredLeavesAndNotWithoutAService) {
  EXPECT_NO_THROW(factory.createTreeFromFile(kSource + "/trees/harvest.xml"));
  {
    // Both ReturnToHovers (the flight to the next viewpoint, and the one in PickFruit, three
    // autoremapped subtrees down) read the very entry Hover and NextViewpoint write.
    bt::Tree t = factory.createTreeFromFile(kSource + "/trees/harvest.xml");
    const auto hover = t.findNodesById("Hover");
    const auto next = t.findNodesById("NextViewpoint");
    const auto back = t.findNodesById("ReturnToHover");
    ASSERT_EQ(hover.size(), 1u);
    ASSERT_EQ(next.size(), 1u);
    ASSERT_EQ(back.size(), 2u);
    const auto* pose = hover[0]->binding("observation")->entry;
    ASSERT_NE(pose, nullptr);
    EXPECT_EQ(next[0]->binding("viewpoint")->entry, pose);
    for (const auto* b : back) EXPECT_EQ(b->binding("observation")->entry, pose);
  }
  services::MissionServices partial = services;
  partial.kill_switch = nullptr;
  bt::BehaviorTreeFactory f;
  runtime::registerHarvestNodes(f, partial);
  try {
    f.createTreeFromFile(kSource + "/trees/harvest.xml");
    FAIL() << "built without a kill switch";
  } catch (const bt::BuildError& e) {
    EXPECT_THAT(e.what(), HasSubstr("harvest.xml"));
    EXPECT_THAT(e.what(), HasSubstr("KillSwitchReleased needs kill switch"));
  }
}

// ---- the declared models cannot drift from the implementations ------------------------------

struct DeclaredPort {
  std::string direction, type, description;
  std::optional<std::string> default_text;
};
struct DeclaredModel {
  std::string kind, description;
  std::map<std::string, DeclaredPort> ports;
};

std::map<std::string, DeclaredModel> readDeclaredModels(const std::string& path) {
  tinyxml2::XMLDocument doc;
  EXPECT_EQ(doc.LoadFile(path.c_str()), tinyxml2::XML_SUCCESS) << path;
  std::map<std::string, DeclaredModel> out;
  const auto* models = doc.RootElement() ? doc.RootElement()->FirstChildElement("TreeNodesModel") : nullptr;
  if (!models) return out;
  for (const auto* e = models->FirstChildElement(); e; e = e->NextSiblingElement()) {
    DeclaredModel& m = out[e->Attribute("ID")];
    m.kind = e->Name();
    // As BT.CPP 4.10 writes it (and Groot2 reads it): the description under <MetadataFields>.
    m.description = "";
    if (const auto* fields = e->FirstChildElement("MetadataFields"))
      for (const auto* f = fields->FirstChildElement("Metadata"); f; f = f->NextSiblingElement("Metadata"))
        if (const char* d = f->Attribute("description")) m.description = d;
    for (const auto* p = e->FirstChildElement(); p; p = p->NextSiblingElement()) {
      if (std::string(p->Name()) == "MetadataFields") continue;
      DeclaredPort& port = m.ports[p->Attribute("name")];
      port.direction = p->Name();
      port.type = p->Attribute("type") ? p->Attribute("type") : "";
      port.description = p->GetText() ? p->GetText() : "";
      if (const char* d = p->Attribute("default")) port.default_text = d;
    }
  }
  return out;
}

TEST_F(Registration, RegisteredModelsAgreeWithTreesHarvestNodesXml) {
  const auto declared = readDeclaredModels(kSource + "/trees/harvest_nodes.xml");
  bt::BehaviorTreeFactory f;
  const auto specs = runtime::registerHarvestNodesWithSpecs(f, services);
  std::set<std::string> registered;
  for (const auto& s : specs) {
    registered.insert(s.id);
    const bt::NodeManifest& m = *f.manifest(s.id);
    auto d = declared.find(s.id);
    if (d == declared.end()) {
      ADD_FAILURE() << s.id << " is registered but not declared in trees/harvest_nodes.xml";
      continue;
    }
    EXPECT_EQ(d->second.kind, bt::toString(m.kind)) << s.id;
    EXPECT_EQ(d->second.description, m.description) << s.id;
    EXPECT_EQ(d->second.ports.size(), m.ports.size()) << s.id << ": port count";
    for (const auto& p : m.ports) {
      auto dp = d->second.ports.find(p.name);
      if (dp == d->second.ports.end()) {
        ADD_FAILURE() << s.id << "." << p.name << " is not declared";
        continue;
      }
      EXPECT_EQ(dp->second.direction, std::string(bt::toString(p.direction)) + "_port") << s.id << "." << p.name;
      // Type names as BT.CPP prints them (std::vector<double, std::allocator<double> >).
      EXPECT_EQ(dp->second.type, p.type ? bt::btcppTypeName(p.type->index) : p.typeName()) << s.id << "." << p.name;
      EXPECT_EQ(dp->second.default_text, p.default_text) << s.id << "." << p.name;
      EXPECT_EQ(dp->second.description, p.description) << s.id << "." << p.name;
    }
  }
  for (const auto& [id, m] : declared)
    EXPECT_TRUE(registered.count(id)) << id << " is declared but has no implementation";
  if (::testing::Test::HasFailure())
    std::cout << "the registered models, to paste into trees/harvest_nodes.xml:\n" << bt::writeTreeNodesModel(f, false);
}

// ---- service-call logging -------------------------------------------------------------------

TEST_F(Registration, ServiceCallsAreLoggedWithTheCallerPathAndTheTickStamp) {
  clock->set(bt::fromSeconds(12.0));
  EXPECT_CALL(flight, takeOff(1.0)).WillOnce(Return(services::FlightCommandResult::refused("not armed")));
  build("<Sequence name=\"s\"><TakeOff name=\"up\"/></Sequence>");
  EXPECT_EQ(tick(), NodeStatus::FAILURE);
  ASSERT_EQ(log.records.size(), 1u);
  const auto& r = log.records[0];
  EXPECT_EQ(r.service, "flight_control/take_off");
  EXPECT_EQ(r.caller, node("TakeOff").path());
  EXPECT_THAT(r.caller, HasSubstr("up"));
  EXPECT_EQ(r.request, "altitude 1");
  EXPECT_EQ(r.response, "refused: not armed");
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.stamp, bt::fromSeconds(12.0));
}

TEST_F(Registration, ADisabledLoggerIsNeverHandedARecord) {
  NiceMock<mocks::MockServiceCallLogger> quiet;
  ON_CALL(quiet, enabled()).WillByDefault(Return(false));
  EXPECT_CALL(quiet, logServiceCall(_)).Times(0);
  services::MissionServices s = services;
  s.logger = &quiet;
  bt::BehaviorTreeFactory f;
  f.setClock(clock);
  runtime::registerHarvestNodes(f, s);
  auto t = f.createTreeFromText(wrap("<Sequence><KillSwitchReleased/><TakeOff/></Sequence>"));
  EXPECT_EQ(t.tickOnce(), NodeStatus::RUNNING);
}

}  // namespace
}  // namespace dronebee::testing
