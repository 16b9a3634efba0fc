// The schema: embedded text, version, idempotence, the readable views, and
// the storage budget of a mechanism row (at most 32 bytes on disk).
#include "catalog/schema.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "catalog/catalogue_reader.h"
#include "catalog/catalogue_writer.h"
#include "catalog/database.h"
#include "catalog/sqlite_error.h"
#include "catalog/statement.h"
#include "engine/numeric/finite_mobility.h"
#include "engine/numeric/screw_check.h"
#include "engine/poc/mobility.h"
#include "tests/catalog/catalogue_fixtures.h"

namespace pocsynth::catalog {
namespace {

using engine::ArrangementPreset;
using testing::Mechanism;

/// Issue 5's budget of 32 bytes, including the query index, plus the one
/// record-header byte of schema version 2's motion column (its value takes no
/// byte on a regular row) and schema version 3's actuation column: one
/// header byte, and 3 value bytes (4 for 5-6 legs) on a mobile checked row
/// (NULL elsewhere), plus schema version 5's degeneracy on every mobile row
/// (motion bits 18-22: the value of a row without the compared bit grows to
/// 3 bytes). The synthetic rows below (every row checked, 6 in 7 mobile, k up
/// to 6, with mobility figures, half the mobile ones degenerate as in the
/// 5-joint catalogue) take 34.5 bytes in v3 and 36.6 in v5; enumerated 3-leg
/// catalogues take less (README, performance table; the 4-joint catalogue's
/// file grew 1.2 % from v4 to v5).
constexpr double kMaxBytesPerMechanismRow = 37.0;

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(CatalogSchema, EmbedsSchemaCatalogueSql) {
  const std::string file = ReadFile(std::string(POCSYNTH_TEST_DATA_DIR) + "/../../schema/catalogue.sql");
  ASSERT_FALSE(file.empty());
  EXPECT_EQ(SchemaSql(), file) << "rebuild: the embedded schema is stale";
}

TEST(CatalogSchema, CreatesVersionOneAndIsIdempotent) {
  Database db(":memory:");
  EXPECT_TRUE(IsEmptyDatabase(db));
  EXPECT_EQ(ReadSchemaVersion(db), std::nullopt);
  ApplySchema(db);
  ApplySchema(db);
  EXPECT_EQ(ReadSchemaVersion(db), kSchemaVersion);
  EXPECT_NO_THROW(CheckSchema(db));
  EXPECT_TRUE(HasQueryIndex(db));
  Statement arrangements(db, "SELECT group_concat(name, ',') FROM (SELECT name FROM arrangements ORDER BY id)");
  arrangements.Step();
  EXPECT_EQ(arrangements.ColumnText(0), "general,parallel,coplanar,concurrent,orthogonal");
}

/// "id=name" of every row of a table with columns id and name, by id.
std::vector<std::string> IdNames(Database& db, const std::string& table) {
  std::vector<std::string> rows;
  Statement select(db, "SELECT id, name FROM " + table + " ORDER BY id");
  while (select.Step()) {
    rows.push_back(std::to_string(select.ColumnInt(0)) + "=" + select.ColumnText(1));
  }
  return rows;
}

/// "value=name" of engine enum values, named by the engine.
template <typename Enum, typename Name>
std::vector<std::string> ValueNames(std::initializer_list<Enum> values, Name name) {
  std::vector<std::string> rows;
  for (Enum value : values) {
    rows.push_back(std::to_string(static_cast<int>(value)) + "=" + name(value));
  }
  return rows;
}

/// The catalogue stores the engine's status enums as they are: each value is
/// the id of the table row of its name, and the tables hold no other row.
TEST(CatalogSchema, StatusTablesNameTheEngineValues) {
  Database db(":memory:");
  ApplySchema(db);
  EXPECT_EQ(IdNames(db, "poc_statuses"),
            ValueNames({PocStatus::kDecided, PocStatus::kDegenerateLeg,
                        PocStatus::kUndecidedGeometry},
                       engine::PocStatusName));
  EXPECT_EQ(IdNames(db, "numeric_statuses"),
            ValueNames({NumericStatus::kOk, NumericStatus::kAmbiguousRank,
                        NumericStatus::kNoGeometry, NumericStatus::kWalkFailed},
                       engine::NumericStatusName));
  EXPECT_EQ(IdNames(db, "mobility_classes"),
            ValueNames({MobilityClass::kRegular, MobilityClass::kShaky, MobilityClass::kSingular},
                       engine::MobilityClassName));
}

/// schema/catalogue.sql writes the joint limit of a leg as a literal (the text
/// of a catalogue's schema stays as it was): its CHECK is engine's
/// kMaxLegJoints.
TEST(CatalogSchema, LegJointsCheckIsTheEngineLimit) {
  Database db(":memory:");
  ApplySchema(db);
  const auto add_leg = [&](int joints) {
    Statement insert(db,
                     "INSERT INTO legs (joints, matrix, chain, t, r, leg_invariant) "
                     "VALUES (?1, ?2, 'R', 0, 1, 1)");
    insert.Bind(1, joints).Bind(2, "[" + std::to_string(joints) + "]");
    insert.Run();
  };
  EXPECT_NO_THROW(add_leg(1));
  EXPECT_NO_THROW(add_leg(kMaxLegJoints));
  EXPECT_THROW(add_leg(0), SqliteError);
  EXPECT_THROW(add_leg(kMaxLegJoints + 1), SqliteError);
}

/// The view mechanism_legs lists positions up to a literal bound: it covers
/// engine's kMaxLegs.
TEST(CatalogSchema, MechanismLegsViewCoversTheLegLimit) {
  CatalogueWriter writer(":memory:", {});
  const std::int64_t rrp = writer.AddLeg(testing::RrpLeg());
  writer.AddMechanism(Mechanism(std::vector<std::int64_t>(kMaxLegs, rrp), 0, 0, 0,
                                std::vector<int>(kMaxLegs - 1, 3)));
  writer.CommitBatch(1);
  Statement count(writer.database(), "SELECT count(*), max(position) FROM mechanism_legs");
  count.Step();
  EXPECT_EQ(count.ColumnInt(0), kMaxLegs);
  EXPECT_EQ(count.ColumnInt(1), kMaxLegs);
}

/// The readable view and the reader give the same notation and label.
TEST(CatalogSchema, ReadableViewMatchesTheReader) {
  CatalogueWriter writer(":memory:", {});
  const std::int64_t rrrp = writer.AddLeg(testing::RrrpLeg());
  const std::int64_t ups = writer.AddLeg(testing::UpsLeg());
  const std::int64_t rrp = writer.AddLeg(testing::RrpLeg());
  const std::int64_t tsai = writer.AddLeg(testing::TsaiLeg());
  MechanismRow checked = Mechanism({rrrp, rrrp, rrrp}, 3, 3, 0, {4, 5},
                                   ArrangementPreset::kCoplanar, ArrangementPreset::kCoplanar);
  checked.numeric = testing::Agreeing(checked);
  writer.AddMechanism(checked);
  writer.AddMechanism(Mechanism({ups, ups, ups, rrp}, 3, 1, 2, {6, 6, 3}));
  writer.AddMechanism(Mechanism({ups, rrp, ups}, 3, 1, 2, {6, 3}, ArrangementPreset::kParallel));
  writer.AddMechanism(Mechanism({tsai, tsai, tsai}, 3, 3, 0, {5, 4}, ArrangementPreset::kGeneral,
                                ArrangementPreset::kOrthogonal));
  writer.AddMechanism(Mechanism({rrp, rrp, rrp}, 0, 0, 0, {3, 3}));
  writer.AddMechanism(Mechanism({rrp}, 3, 0, 3, {}));
  writer.AddMechanism(Mechanism({rrrp, rrrp}, 4, 3, 1, {4}));
  writer.CommitBatch(7);

  Statement view(writer.database(),
                 "SELECT notation, label, legs, joints, base, platform, overconstraints, "
                 "numeric_dof, agrees, status FROM mechanisms_readable ORDER BY id");
  CatalogueReader reader(writer.database());
  Filter all;
  all.order = Order::kId;
  for (const CatalogueEntry& entry : reader.Query(all)) {
    ASSERT_TRUE(view.Step());
    EXPECT_EQ(view.ColumnText(0), entry.notation);
    EXPECT_EQ(view.ColumnText(1), entry.label);
    EXPECT_EQ(view.ColumnInt(2), entry.mechanism.leg_count());
    EXPECT_EQ(view.ColumnInt(3), entry.mechanism.joints);
    EXPECT_EQ(view.ColumnText(4), engine::PresetName(entry.mechanism.base));
    EXPECT_EQ(view.ColumnText(5), engine::PresetName(entry.mechanism.platform));
    EXPECT_EQ(view.ColumnInt(6), entry.mechanism.overconstraints());
    EXPECT_EQ(view.ColumnIsNull(7), !entry.mechanism.numeric.has_value());
    EXPECT_EQ(view.ColumnText(9), "decided");
  }
  EXPECT_FALSE(view.Step());

  Statement counts(writer.database(), "SELECT t, r, label, mechanisms FROM label_counts ORDER BY t, r");
  std::vector<LabelCount> from_view;
  while (counts.Step()) {
    from_view.push_back(
        {counts.ColumnInt(0), counts.ColumnInt(1), counts.ColumnText(2), counts.ColumnInt64(3)});
  }
  EXPECT_EQ(from_view, reader.CountByLabel());
  EXPECT_EQ(from_view.size(), 5u);  // 0, 1T2R, 3R, 3T, 3T1R

  Statement notations(writer.database(),
                      "SELECT group_concat(notation || ' | ' || label, '\n') FROM "
                      "(SELECT notation, label FROM mechanisms_readable ORDER BY id)");
  notations.Step();
  EXPECT_EQ(notations.ColumnText(0),
            "3-R||R||R||P, base coplanar, platform coplanar | 3T\n"
            "R_|_R-P-R*R*R x3 + R_|_R_|_P | 1T2R\n"
            "R_|_R-P-R*R*R + R_|_R_|_P + R_|_R-P-R*R*R, base parallel | 1T2R\n"
            "3-R_|_R-P-R_|_R; 1||5; 2||4, platform orthogonal | 3T\n"
            "3-R_|_R_|_P | 0\n"
            "R_|_R_|_P | 3R\n"
            "2-R||R||R||P | 3T1R");
}

TEST(CatalogSchema, MechanismLegsViewListsEveryPosition) {
  CatalogueWriter writer(":memory:", {});
  const std::int64_t ups = writer.AddLeg(testing::UpsLeg());
  const std::int64_t rrp = writer.AddLeg(testing::RrpLeg());
  writer.AddMechanism(Mechanism({rrp, rrp, rrp}, 0, 0, 0, {3, 3}));
  writer.AddMechanism(Mechanism({ups, ups, ups, rrp}, 3, 1, 2, {6, 6, 3}));
  writer.CommitBatch(2);
  Statement legs(writer.database(),
                 "SELECT group_concat(mechanism || ':' || position || '=' || chain, ' ') FROM "
                 "(SELECT ml.mechanism, ml.position, l.chain FROM mechanism_legs AS ml "
                 " JOIN legs AS l ON l.id = ml.leg ORDER BY ml.mechanism, ml.position)");
  legs.Step();
  EXPECT_EQ(legs.ColumnText(0),
            "1:1=R_|_R_|_P 1:2=R_|_R_|_P 1:3=R_|_R_|_P 2:1=R_|_R-P-R*R*R 2:2=R_|_R-P-R*R*R "
            "2:3=R_|_R-P-R*R*R 2:4=R_|_R_|_P");
}

TEST(CatalogSchema, AMechanismRowStaysWithinTheByteBudgetOnDisk) {
  // 200 000 synthetic rows (k = 2..6, every preset pair, numeric check on
  // all, 1 in 8 with mixed legs) over 500 legs, written and finished as a
  // run is; the file size includes the legs, leg sets and query index.
  constexpr int kRows = 200000;
  testing::TempDir dir;
  const std::string path = dir.File("size.db");
  {
    CatalogueWriter writer(path, {});
    testing::SyntheticRows rows(testing::AddSyntheticLegs(writer, 500), 1234);
    for (int i = 1; i <= kRows; ++i) {
      writer.AddMechanism(rows.Next());
      if (i % 50000 == 0) writer.CommitBatch(i);
    }
    writer.FinishRun();
  }
  Database db(path, Database::Mode::kReadOnly);
  Statement size(db, "SELECT page_count * page_size FROM pragma_page_count(), pragma_page_size()");
  size.Step();
  const double bytes_per_row = static_cast<double>(size.ColumnInt64(0)) / kRows;
  RecordProperty("bytes_per_row", std::to_string(bytes_per_row));
  EXPECT_LE(bytes_per_row, kMaxBytesPerMechanismRow);
  std::printf("catalogue: %.2f bytes per mechanism row (%d rows)\n", bytes_per_row, kRows);
}

}  // namespace
}  // namespace pocsynth::catalog
