// CatalogueReader: filters, "simplest first" and id order, limits, counts,
// entries with legs and notation, runs.
#include "catalog/catalogue_reader.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "catalog/catalogue_writer.h"
#include "catalog/database.h"
#include "catalog/statement.h"
#include "engine/error.h"
#include "tests/catalog/catalogue_fixtures.h"

namespace pocsynth::catalog {
namespace {

using engine::ArrangementPreset;
using testing::Mechanism;

/// A small catalogue: ids 1..8 in this order.
///   1: 3 x RRRP (12 joints)      3T   dof 3
///   2: 4 x RRRP (16 joints)      3T   dof 3
///   3: 2 x RRP  (6 joints)       1T2R dof 3
///   4: 3 x RRP  (9 joints)       3T   dof 2
///   5: 3 x UPS + RRP (21 joints) 1T2R dof 3, mixed
///   6: 3 x RRP  (9 joints)       3T   dof 3, base parallel
///   7: 2 x RRRP (8 joints)       3T1R dof 4
///   8: 3 x RRP  (9 joints)       0    dof 0
class CatalogueReaderTest : public ::testing::Test {
 protected:
  CatalogueReaderTest() : writer_(":memory:", Options()) {
    rrrp_ = writer_.AddLeg(testing::RrrpLeg());
    ups_ = writer_.AddLeg(testing::UpsLeg());
    rrp_ = writer_.AddLeg(testing::RrpLeg());
    writer_.AddMechanism(Mechanism({rrrp_, rrrp_, rrrp_}, 3, 3, 0, {4, 5},
                                   ArrangementPreset::kCoplanar, ArrangementPreset::kCoplanar));
    writer_.AddMechanism(Mechanism({rrrp_, rrrp_, rrrp_, rrrp_}, 3, 3, 0, {4, 5, 5}));
    writer_.AddMechanism(Mechanism({rrp_, rrp_}, 3, 1, 2, {3}));
    writer_.AddMechanism(Mechanism({rrp_, rrp_, rrp_}, 2, 3, 0, {4, 3}));
    MechanismRow tricept = Mechanism({ups_, ups_, ups_, rrp_}, 3, 1, 2, {6, 6, 3});
    tricept.numeric = testing::Agreeing(tricept);
    writer_.AddMechanism(tricept);
    writer_.AddMechanism(Mechanism({rrp_, rrp_, rrp_}, 3, 3, 0, {4, 2}, ArrangementPreset::kParallel));
    writer_.AddMechanism(Mechanism({rrrp_, rrrp_}, 4, 3, 1, {4}));
    writer_.AddMechanism(Mechanism({rrp_, rrp_, rrp_}, 0, 0, 0, {3, 3}));
    writer_.CommitBatch(8);
    writer_.FinishRun();
  }

  static WriterOptions Options() {
    WriterOptions options;
    options.parameters = R"({"legs":"2-4","max_joints":6})";
    options.program_version = "test";
    return options;
  }

  std::vector<std::int64_t> QueryIds(const Filter& filter) {
    CatalogueReader reader(writer_.database());
    std::vector<std::int64_t> ids;
    for (const CatalogueEntry& entry : reader.Query(filter)) ids.push_back(entry.mechanism.id);
    return ids;
  }

  static Filter Motion(int t, int r) {
    Filter filter;
    filter.t = t;
    filter.r = r;
    return filter;
  }

  CatalogueWriter writer_;
  std::int64_t rrrp_ = 0;
  std::int64_t ups_ = 0;
  std::int64_t rrp_ = 0;
};

using Ids = std::vector<std::int64_t>;

TEST_F(CatalogueReaderTest, ListsAMotionSimplestFirst) {
  // 3T: joints 9 (ids 4, 6), 12 (1), 16 (2).
  EXPECT_EQ(QueryIds(Motion(3, 0)), (Ids{4, 6, 1, 2}));
  EXPECT_EQ(QueryIds(Motion(1, 2)), (Ids{3, 5}));
  EXPECT_EQ(QueryIds(Motion(0, 0)), (Ids{8}));
  EXPECT_EQ(QueryIds(Motion(3, 3)), Ids{});
}

TEST_F(CatalogueReaderTest, FiltersByDofLegsAndLimit) {
  Filter filter = Motion(3, 0);
  filter.dof = 3;
  EXPECT_EQ(QueryIds(filter), (Ids{6, 1, 2}));
  filter.legs = 3;
  EXPECT_EQ(QueryIds(filter), (Ids{6, 1}));
  filter.limit = 1;
  EXPECT_EQ(QueryIds(filter), (Ids{6}));
  Filter legs_only;
  legs_only.legs = 2;
  EXPECT_EQ(QueryIds(legs_only), (Ids{3, 7}));
  Filter dof_only;
  dof_only.dof = 3;
  EXPECT_EQ(QueryIds(dof_only), (Ids{3, 6, 1, 2, 5}));
}

TEST_F(CatalogueReaderTest, FiltersByTranslationsOrRotationsAlone) {
  Filter t_only;
  t_only.t = 3;
  EXPECT_EQ(QueryIds(t_only), (Ids{7, 4, 6, 1, 2}));  // 8 joints first
  t_only.legs = 3;
  EXPECT_EQ(QueryIds(t_only), (Ids{4, 6, 1}));
  Filter r_only;
  r_only.r = 2;
  EXPECT_EQ(QueryIds(r_only), (Ids{3, 5}));
}

TEST_F(CatalogueReaderTest, FullListingByIdOrSimplestFirst) {
  Filter by_id;
  by_id.order = Order::kId;
  EXPECT_EQ(QueryIds(by_id), (Ids{1, 2, 3, 4, 5, 6, 7, 8}));
  // 4, 6, 8 share joints, legs and prismatic joints: 4 has the fewest
  // overconstraints (5); 6 and 8 have 6 each, and 8's general base comes
  // before 6's parallel one.
  EXPECT_EQ(QueryIds(Filter{}), (Ids{3, 7, 4, 8, 6, 1, 2, 5}));
}

TEST_F(CatalogueReaderTest, EntriesCarryLegsNotationAndLabel) {
  CatalogueReader reader(writer_.database());
  Filter filter = Motion(1, 2);
  const std::vector<CatalogueEntry> entries = reader.Query(filter);
  ASSERT_EQ(entries.size(), 2u);
  const CatalogueEntry& tricept = entries[1];
  EXPECT_EQ(tricept.label, "1T2R");
  EXPECT_EQ(tricept.notation, "R_|_R-P-R*R*R x3 + R_|_R_|_P");
  ASSERT_EQ(tricept.legs.size(), 4u);
  EXPECT_EQ(tricept.legs[0].matrix, testing::UpsLeg().matrix);
  EXPECT_EQ(tricept.legs[3].chain, "R_|_R_|_P");
  EXPECT_EQ(tricept.mechanism.legs, (Ids{ups_, ups_, ups_, rrp_}));
  EXPECT_EQ(tricept.mechanism.joints, 21);
  EXPECT_EQ(tricept.mechanism.overconstraints(), 3);
  ASSERT_TRUE(tricept.mechanism.numeric.has_value());
  EXPECT_TRUE(tricept.mechanism.numeric->agrees);
  EXPECT_FALSE(entries[0].mechanism.numeric.has_value());

  const std::vector<CatalogueEntry> first = reader.Query(Motion(3, 0));
  EXPECT_EQ(first[2].notation, "3-R||R||R||P, base coplanar, platform coplanar");
  EXPECT_EQ(first[1].notation, "3-R_|_R_|_P, base parallel");
  EXPECT_EQ(reader.Query(Motion(0, 0))[0].label, "0");
}

TEST_F(CatalogueReaderTest, ForEachStreamsTheSameEntries) {
  CatalogueReader reader(writer_.database());
  std::vector<std::string> notations;
  reader.ForEach(Motion(3, 0), [&](const CatalogueEntry& entry) {
    notations.push_back(entry.notation);
  });
  std::vector<std::string> expected;
  for (const CatalogueEntry& entry : reader.Query(Motion(3, 0))) expected.push_back(entry.notation);
  EXPECT_EQ(notations, expected);
}

TEST_F(CatalogueReaderTest, CountsAndCountsByLabel) {
  CatalogueReader reader(writer_.database());
  EXPECT_EQ(reader.Count({}), 8);
  Filter filter = Motion(3, 0);
  filter.limit = 1;  // ignored by Count
  EXPECT_EQ(reader.Count(filter), 4);
  const std::vector<LabelCount> expected = {
      {0, 0, "0", 1}, {1, 2, "1T2R", 2}, {3, 0, "3T", 4}, {3, 1, "3T1R", 1}};
  EXPECT_EQ(reader.CountByLabel(), expected);
}

TEST_F(CatalogueReaderTest, ReadsLegsAndRuns) {
  CatalogueReader reader(writer_.database());
  const std::vector<LegRow> legs = reader.Legs();
  ASSERT_EQ(legs.size(), 3u);
  EXPECT_EQ(legs[0].chain, "R||R||R||P");
  EXPECT_EQ(legs[0].id, rrrp_);
  EXPECT_THROW(reader.Leg(42), Error);
  const std::vector<RunInfo> runs = reader.Runs();
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].parameters, R"({"legs":"2-4","max_joints":6})");
  EXPECT_EQ(runs[0].resume_point, 8);
  EXPECT_EQ(runs[0].status, RunStatus::kFinished);
  EXPECT_EQ(runs[0].started_at.size(), 24u);  // 2025-01-31T12:00:00.000Z
}

TEST_F(CatalogueReaderTest, MotionQueryUsesTheIndexAndTestsLegsOnIt) {
  Statement plan(writer_.database(),
                 "EXPLAIN QUERY PLAN SELECT id, leg_ref, code FROM mechanisms "
                 "WHERE poc_key BETWEEN ? AND ? AND (poc_key & 7) = ? ORDER BY poc_key, id");
  std::string text;
  while (plan.Step()) text += plan.ColumnText(3) + "\n";
  EXPECT_NE(text.find("USING INDEX mechanisms_by_poc"), std::string::npos) << text;
  EXPECT_EQ(text.find("TEMP B-TREE"), std::string::npos) << text;
}

// Every field written comes back, the actuation of rows of every leg count
// included (its field widths depend on k), by a listing, by id, and for a
// first row that has an actuation.
TEST(CatalogueReader, RowsOfMixedLegCountsRoundTrip) {
  CatalogueWriter writer(":memory:", {});
  testing::SyntheticRows rows(testing::AddSyntheticLegs(writer, 50), 99);
  std::vector<MechanismRow> written;
  while (written.size() < 2000) {
    MechanismRow row = rows.Next();
    if (written.empty() && !row.actuation) continue;  // the first row has one
    row.id = writer.AddMechanism(row);
    written.push_back(std::move(row));
  }
  writer.CommitBatch(2000);
  CatalogueReader reader(writer.database());
  Filter all;
  all.order = Order::kId;
  std::size_t i = 0;
  int actuated = 0;
  reader.ForEach(all, [&](const CatalogueEntry& entry) {
    ASSERT_LT(i, written.size());
    MechanismRow expected = written[i++];
    expected.joints = entry.mechanism.joints;  // computed by the writer
    EXPECT_EQ(entry.mechanism, expected) << "row " << expected.id;
    actuated += entry.mechanism.actuation.has_value();
  });
  EXPECT_EQ(i, written.size());
  EXPECT_GT(actuated, 1000);
  for (const std::size_t at : {std::size_t{0}, std::size_t{7}, std::size_t{1999}}) {
    const auto entry = reader.Entry(written[at].id);
    ASSERT_TRUE(entry);
    EXPECT_EQ(entry->mechanism.actuation, written[at].actuation) << "id " << written[at].id;
  }
}

TEST(CatalogueReader, RefusesANonCatalogue) {
  Database db(":memory:");
  db.Execute("CREATE TABLE x (y)");
  EXPECT_THROW(CatalogueReader reader(db), Error);
}

}  // namespace
}  // namespace pocsynth::catalog
