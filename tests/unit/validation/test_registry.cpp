#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>

#include "graphs.hpp"
#include "routegraph/error.hpp"
#include "routegraph/validation/validate.hpp"

using namespace routegraph::validation;
using testing::ElementsAre;

namespace {
Check dummy(std::string id, std::function<void(const CheckContext&)> run = [](const CheckContext&) {}) {
  return Check{std::move(id), Severity::warning, "test check", std::move(run)};
}

Registry three_checks() {
  Registry r;
  r.add(dummy("topology.a"));
  r.add(dummy("topology.b"));
  r.add(dummy("corridor.c"));
  return r;
}

std::vector<std::string> ids(const std::vector<const Check*>& checks) {
  std::vector<std::string> out;
  for (const Check* c : checks) out.push_back(c->id);
  return out;
}
}  // namespace

TEST(Severity, Names) {
  EXPECT_EQ(to_string(Severity::info), "info");
  EXPECT_EQ(to_string(Severity::warning), "warning");
  EXPECT_EQ(to_string(Severity::error), "error");
}

TEST(Issues, HasErrors) {
  std::vector<Issue> list{{Severity::warning, "x.y", "", "w"}};
  EXPECT_FALSE(has_errors(list));
  list.push_back({Severity::error, "x.z", "", "e"});
  EXPECT_TRUE(has_errors(list));
}

TEST(Registry, RejectsDuplicateAndEmptyChecks) {
  Registry r = three_checks();
  EXPECT_THROW(r.add(dummy("topology.a")), routegraph::ContractError);
  EXPECT_THROW(r.add(dummy("")), routegraph::ContractError);
  EXPECT_THROW(r.add(Check{"x.no_function", Severity::info, "", {}}), routegraph::ContractError);
}

TEST(Registry, EmptySelectionIsEverythingInRegistryOrder) {
  EXPECT_THAT(ids(three_checks().select("")), ElementsAre("topology.a", "topology.b", "corridor.c"));
}

TEST(Registry, GlobAndExactPatterns) {
  const Registry r = three_checks();
  EXPECT_THAT(ids(r.select("topology.*")), ElementsAre("topology.a", "topology.b"));
  EXPECT_THAT(ids(r.select("corridor.c, topology.b")), ElementsAre("topology.b", "corridor.c"));
  EXPECT_THAT(ids(r.select("*.c")), ElementsAre("corridor.c"));
  EXPECT_THAT(ids(r.select("*")), ElementsAre("topology.a", "topology.b", "corridor.c"));
}

TEST(Registry, ExclusionPatterns) {
  const Registry r = three_checks();
  EXPECT_THAT(ids(r.select("topology.*,-topology.b")), ElementsAre("topology.a"));
  EXPECT_THAT(ids(r.select("-topology.*")), ElementsAre("corridor.c"));  // exclusions only: from all
  EXPECT_TRUE(r.select("-*").empty());
}

TEST(Registry, UnknownPatternIsAContractError) {
  const Registry r = three_checks();
  EXPECT_THROW(r.select("topology.typo"), routegraph::ContractError);
  EXPECT_THROW(r.select("topology.*,-nothing.*"), routegraph::ContractError);
  EXPECT_THROW(r.select("-"), routegraph::ContractError);
  EXPECT_THROW(validate(testgraphs::clean_graph(), "no_such_check"), routegraph::ContractError);
}

TEST(Registry, BuiltinRegistryHasEveryDocumentedCheck) {
  const Registry r = builtin_registry();
  const std::vector<std::string> expected = {
      "reference.dangling_node", "id.duplicate_node", "id.duplicate_corridor", "id.empty",
      "node.coordinate_invalid", "node.coincident", "corridor.length_invalid", "corridor.length_implausible",
      "corridor.width_invalid", "corridor.width_implausible", "corridor.geometry_endpoint_mismatch",
      "corridor.length_mismatch", "corridor.self_loop", "corridor.duplicate_parallel", "topology.unreachable_node",
      "topology.not_strongly_connected", "levels.vertical_same_level", "levels.lift_misaligned",
      "levels.unreachable_level", "levels.undeclared_level", "geo.origin_invalid",
      "geometry.crossing_without_node", "ambiguity.indistinguishable", "ambiguity.summary"};
  EXPECT_EQ(ids(r.select("")), expected);
  for (const Check& c : r.checks()) EXPECT_FALSE(c.description.empty()) << c.id;
}

TEST(Validate, RunsChecksInOrderAndCountsSeverities) {
  Registry r;
  r.add(dummy("first.check", [](const CheckContext& c) { c.report(Severity::error, "x", "one"); }));
  r.add(dummy("second.check", [](const CheckContext& c) {
    c.report(Severity::info, "", "two");
    c.report(Severity::warning, "y", "three");
  }));
  const Report report = validate(testgraphs::clean_graph(), r);
  EXPECT_THAT(report.checks_run, ElementsAre("first.check", "second.check"));
  ASSERT_EQ(report.issues.size(), 3u);
  EXPECT_EQ(report.issues[0].check_id, "first.check");
  EXPECT_EQ(report.issues[0].element_id, "x");
  EXPECT_EQ(report.issues[2].check_id, "second.check");
  EXPECT_EQ(report.errors, 1u);
  EXPECT_EQ(report.warnings, 1u);
  EXPECT_EQ(report.infos, 1u);
  EXPECT_TRUE(report.has_errors());
}

TEST(Validate, ExceptionInACheckBecomesAnInternalError) {
  Registry r;
  r.add(dummy("broken.check", [](const CheckContext& c) {
    c.report(Severity::warning, "before", "kept");
    throw std::runtime_error("boom");
  }));
  r.add(dummy("weird.check", [](const CheckContext&) { throw 42; }));
  r.add(dummy("fine.check", [](const CheckContext& c) { c.report(Severity::info, "", "still runs"); }));
  const Report report = validate(testgraphs::clean_graph(), r);
  ASSERT_EQ(report.issues.size(), 4u);
  EXPECT_EQ(report.issues[0].element_id, "before");
  EXPECT_EQ(report.issues[1].check_id, "internal.check_failed");
  EXPECT_EQ(report.issues[1].severity, Severity::error);
  EXPECT_THAT(report.issues[1].message, testing::HasSubstr("broken.check"));
  EXPECT_THAT(report.issues[1].message, testing::HasSubstr("boom"));
  EXPECT_EQ(report.issues[2].check_id, "internal.check_failed");
  EXPECT_THAT(report.issues[2].message, testing::HasSubstr("weird.check"));
  EXPECT_EQ(report.issues[3].check_id, "fine.check");
  EXPECT_EQ(report.errors, 2u);
}

TEST(Validate, BadAmbiguityOptionsFailTheCheckNotTheRun) {
  Options options;
  options.ambiguity.max_corners = 0;
  const Report report = validate(testgraphs::clean_graph(), "ambiguity.*", options);
  ASSERT_EQ(report.issues.size(), 2u);
  EXPECT_EQ(report.issues[0].check_id, "internal.check_failed");
}

TEST(Validate, CleanGraphIsSilent) {
  const Report report = validate(testgraphs::clean_graph());
  ASSERT_EQ(report.issues.size(), 1u) << report.issues[0].check_id << " " << report.issues[0].message;
  EXPECT_EQ(report.issues[0].check_id, "ambiguity.summary");
  EXPECT_EQ(report.issues[0].severity, Severity::info);
  EXPECT_EQ(report.checks_run.size(), builtin_registry().checks().size());
}
