// The packed mechanism code: C++ round trip, range errors, and agreement with
// the mechanisms_unpacked view of schema/catalogue.sql; leg-set JSON.
#include "catalog/row_codec.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "catalog/database.h"
#include "catalog/schema.h"
#include "catalog/statement.h"
#include "engine/error.h"
#include "engine/analysis/degenerate_geometry.h"
#include "tests/catalog/catalogue_fixtures.h"

namespace pocsynth::catalog {
namespace {

using engine::ArrangementPreset;

/// A random row within the layout's ranges, numeric check or not.
MechanismRow RandomRow(std::mt19937& random) {
  const auto uniform = [&](int low, int high) {
    return std::uniform_int_distribution<int>(low, high)(random);
  };
  MechanismRow row;
  row.legs.assign(uniform(1, kMaxLegs), 1);
  row.base = static_cast<ArrangementPreset>(uniform(0, 4));
  row.platform = static_cast<ArrangementPreset>(uniform(0, 4));
  row.dof = uniform(0, kMaxDof);
  row.t = uniform(0, 3);
  row.r = uniform(0, 3);
  for (int j = 1; j < row.leg_count(); ++j) row.loop_xi.push_back(uniform(0, 6));
  row.status = static_cast<PocStatus>(uniform(0, 2));
  if (uniform(0, 2) != 0) {
    NumericRow numeric;
    numeric.dof = uniform(0, kMaxDof);
    numeric.t = uniform(0, 3);
    numeric.r = uniform(0, 3);
    numeric.full_cycle = uniform(0, 1) == 1;
    numeric.agrees = uniform(0, 1) == 1;
    numeric.status = static_cast<NumericStatus>(uniform(0, 3));
    row.numeric = numeric;
  }
  row.joints = uniform(row.leg_count(), 36);
  return row;
}

TEST(CatalogRowCodec, RoundTripsEveryField) {
  std::mt19937 random(20240531);
  for (int i = 0; i < 20000; ++i) {
    const MechanismRow row = RandomRow(random);
    MechanismRow back;
    back.id = row.id;
    const int k = UnpackMechanismCode(PackMechanismCode(row, row.joints), back);
    ASSERT_EQ(k, row.leg_count());
    back.legs = row.legs;
    ASSERT_EQ(back, row) << "row " << i;
  }
}

TEST(CatalogRowCodec, TypicalRowsFitInSixBytes) {
  // The storage budget rests on this: SQLite stores an integer below 2^47 in
  // 6 bytes. A six-legged row whose numeric check agrees is the largest
  // common case.
  MechanismRow row = testing::Mechanism({1, 1, 1, 1, 1, 1}, 6, 3, 3, {6, 6, 6, 6, 6},
                                        ArrangementPreset::kOrthogonal,
                                        ArrangementPreset::kOrthogonal);
  row.status = PocStatus::kUndecidedGeometry;
  row.numeric = testing::Agreeing(row);
  row.numeric->status = NumericStatus::kWalkFailed;
  EXPECT_LT(PackMechanismCode(row, 36), std::int64_t{1} << 47);
}

TEST(CatalogRowCodec, PocKeyOrdersByMotionThenJointsThenLegs) {
  EXPECT_LT(PocKey(3, 0, 36, 6), PocKey(3, 1, 1, 1));
  EXPECT_LT(PocKey(3, 0, 12, 6), PocKey(3, 0, 13, 2));
  EXPECT_LT(PocKey(3, 0, 12, 3), PocKey(3, 0, 12, 4));
  MechanismRow row = testing::Mechanism({1, 1, 1}, 3, 3, 0, {3, 3});
  EXPECT_EQ(PackMechanismCode(row, 12) & ((1 << code_bits::kPocKeyBits) - 1), PocKey(3, 0, 12, 3));
}

TEST(CatalogRowCodec, OutOfRangeFieldsThrowNamingTheField) {
  const MechanismRow good = testing::Mechanism({1, 1, 1}, 3, 3, 0, {3, 3});
  const auto message = [](MechanismRow row, int joints = 12) {
    try {
      PackMechanismCode(row, joints);
    } catch (const Error& error) {
      return std::string(error.what());
    }
    return std::string("no error");
  };
  MechanismRow row = good;
  row.dof = 32;
  EXPECT_NE(message(row).find("dof 32"), std::string::npos);
  row = good;
  row.loop_xi = {3};
  EXPECT_NE(message(row).find("loop xi"), std::string::npos);
  row = good;
  row.loop_xi = {3, 7};
  EXPECT_NE(message(row).find("loop xi 7"), std::string::npos);
  row = good;
  row.t = 4;
  EXPECT_NE(message(row).find("t 4"), std::string::npos);
  row = good;
  row.legs.assign(7, 1);
  EXPECT_NE(message(row).find("leg count 7"), std::string::npos);
  row = good;
  row.base = ArrangementPreset::kMatrix;
  EXPECT_NE(message(row).find("base given as a matrix"), std::string::npos);
  row = good;
  row.numeric = testing::Agreeing(row);
  row.numeric->r = -1;
  EXPECT_NE(message(row).find("numeric r -1"), std::string::npos);
  EXPECT_NE(message(good, 37).find("total joints 37"), std::string::npos);
}

TEST(CatalogRowCodec, UnpackedViewDecodesLikeTheCode) {
  Database db(":memory:");
  ApplySchema(db);
  Statement insert(db, "INSERT INTO mechanisms (id, leg_ref, code) VALUES (?1, 1, ?2)");
  std::mt19937 random(7);
  std::vector<MechanismRow> rows;
  for (int i = 0; i < 2000; ++i) {
    rows.push_back(RandomRow(random));
    insert.Bind(1, i).Bind(2, PackMechanismCode(rows.back(), rows.back().joints)).Run();
  }
  Statement select(db,
                   "SELECT k, joints, t, r, dof, base, platform, status, checked, numeric_status,"
                   " full_cycle, agrees, numeric_dof, numeric_t, numeric_r, overconstraints,"
                   " xi1, xi2, xi3, xi4, xi5, poc_key, label FROM mechanisms_unpacked ORDER BY id");
  for (const MechanismRow& row : rows) {
    ASSERT_TRUE(select.Step());
    EXPECT_EQ(select.ColumnInt(0), row.leg_count());
    EXPECT_EQ(select.ColumnInt(1), row.joints);
    EXPECT_EQ(select.ColumnInt(2), row.t);
    EXPECT_EQ(select.ColumnInt(3), row.r);
    EXPECT_EQ(select.ColumnInt(4), row.dof);
    EXPECT_EQ(select.ColumnInt(5), static_cast<int>(row.base));
    EXPECT_EQ(select.ColumnInt(6), static_cast<int>(row.platform));
    EXPECT_EQ(select.ColumnInt(7), static_cast<int>(row.status));
    EXPECT_EQ(select.ColumnInt(8), row.numeric ? 1 : 0);
    if (row.numeric) {
      EXPECT_EQ(select.ColumnOptionalInt64(9), static_cast<int>(row.numeric->status));
      EXPECT_EQ(select.ColumnOptionalInt64(10), row.numeric->full_cycle ? 1 : 0);
      EXPECT_EQ(select.ColumnOptionalInt64(11), row.numeric->agrees ? 1 : 0);
      EXPECT_EQ(select.ColumnOptionalInt64(12), row.numeric->dof);
      EXPECT_EQ(select.ColumnOptionalInt64(13), row.numeric->t);
      EXPECT_EQ(select.ColumnOptionalInt64(14), row.numeric->r);
    } else {
      for (int column = 9; column <= 14; ++column) EXPECT_TRUE(select.ColumnIsNull(column));
    }
    EXPECT_EQ(select.ColumnInt(15), row.overconstraints());
    for (int j = 0; j < 5; ++j) {
      if (j < row.leg_count() - 1) {
        EXPECT_EQ(select.ColumnOptionalInt64(16 + j), row.loop_xi[j]);
      } else {
        EXPECT_TRUE(select.ColumnIsNull(16 + j));
      }
    }
    EXPECT_EQ(select.ColumnInt64(21), PocKey(row.t, row.r, row.joints, row.leg_count()));
    EXPECT_EQ(select.ColumnText(22), engine::MotionLabel(row.t, row.r));
  }
}

// A random actuation for a row of k legs: undecided, none, or a best scheme
// of up to 6 driven joints (sometimes two in one leg: the mask form).
std::optional<ActuationRow> RandomActuation(std::mt19937& random, int k) {
  const auto uniform = [&](int low, int high) {
    return std::uniform_int_distribution<int>(low, high)(random);
  };
  const int kind = uniform(0, 5);
  if (kind == 0) return std::nullopt;
  ActuationRow a;
  if (kind == 1) {
    a.decided = false;
    return a;
  }
  a.schemes = kind == 2 ? 0 : uniform(1, kMaxStoredSchemes);
  if (a.schemes == 0) return a;
  const bool two_in_a_leg = kind == 5;
  for (int l = 0; l < k; ++l) {
    if (uniform(0, 3) == 0) continue;  // a leg without a motor
    a.best |= std::uint64_t{1} << (6 * l + uniform(0, 5));
    if (two_in_a_leg) a.best |= std::uint64_t{1} << (6 * l + uniform(0, 5));
  }
  if (a.best == 0) a.best = 1;
  return a;
}

// The compact form written independently of the view: per leg the driven
// positions joined by '+', '-' for none, legs joined by '/'.
std::string CompactText(std::uint64_t best, int k) {
  std::string out;
  for (int l = 0; l < k; ++l) {
    std::string leg;
    for (int j = 0; j < 6; ++j) {
      if ((best >> (6 * l + j)) & 1U) leg += (leg.empty() ? "" : "+") + std::to_string(j + 1);
    }
    out += (l ? "/" : "") + (leg.empty() ? "-" : leg);
  }
  return out;
}

TEST(CatalogRowCodec, ActuationRoundTripsAndTheViewDecodesIt) {
  Database db(":memory:");
  ApplySchema(db);
  Statement insert(db,
                   "INSERT INTO mechanisms (id, leg_ref, code, actuation) VALUES (?1, 1, ?2, ?3)");
  std::mt19937 random(13);
  std::vector<MechanismRow> rows;
  for (int i = 0; i < 3000; ++i) {
    MechanismRow row = RandomRow(random);
    row.actuation = RandomActuation(random, row.leg_count());
    const std::optional<std::int64_t> packed = PackActuationCode(row);
    EXPECT_EQ(packed.has_value(), row.actuation.has_value());
    MechanismRow back = row;
    UnpackActuationCode(packed, back);
    ASSERT_EQ(back.actuation, row.actuation) << "row " << i;
    insert.Bind(1, i).Bind(2, PackMechanismCode(row, row.joints)).Bind(3, packed).Run();
    rows.push_back(std::move(row));
  }
  Statement select(db,
                   "SELECT actuation_status, schemes, best_scheme, base_actuated FROM "
                   "mechanisms_readable ORDER BY id");
  int base = 0;
  for (const MechanismRow& row : rows) {
    ASSERT_TRUE(select.Step());
    const std::string status = select.ColumnText(0);
    if (!row.actuation) {
      EXPECT_EQ(status, "not checked");
      EXPECT_TRUE(select.ColumnIsNull(1));
      continue;
    }
    if (!row.actuation->decided) {
      EXPECT_EQ(status, "undecided");
      EXPECT_TRUE(select.ColumnIsNull(1) && select.ColumnIsNull(2) && select.ColumnIsNull(3));
      continue;
    }
    EXPECT_EQ(status, "decided");
    EXPECT_EQ(select.ColumnInt(1), row.actuation->schemes);
    if (row.actuation->schemes == 0) {
      EXPECT_TRUE(select.ColumnIsNull(2));
      EXPECT_EQ(select.ColumnInt(3), 0);
      continue;
    }
    EXPECT_EQ(select.ColumnText(2), CompactText(row.actuation->best, row.leg_count()));
    bool first_only = true;
    for (int l = 0; l < row.leg_count(); ++l) {
      first_only = first_only && ((row.actuation->best >> (6 * l)) & 62) == 0;
    }
    EXPECT_EQ(select.ColumnInt(3), first_only ? 1 : 0) << CompactText(row.actuation->best, row.leg_count());
    base += first_only;
  }
  EXPECT_GT(base, 50);  // the random rows hold base-mounted schemes too
}

TEST(CatalogRowCodec, UndecidedFiniteMobilityAndModesRoundTripAndTheViewShowsThem) {
  Database db(":memory:");
  ApplySchema(db);
  Statement insert(db, "INSERT INTO mechanisms (id, leg_ref, code, motion) VALUES (?1, 1, ?2, ?3)");
  std::mt19937 random(17);
  std::vector<bool> decided;
  std::vector<bool> leaves;
  std::vector<bool> keeps;
  std::vector<std::optional<engine::MotionFigures>> without;
  for (int i = 0; i < 200; ++i) {
    MechanismRow row = RandomRow(random);
    row.mobility.instantaneous_dof = row.dof;
    row.mobility.instantaneous_t = row.t;
    row.mobility.instantaneous_r = row.r;
    row.mobility.decided = i % 3 != 0;
    row.mobility.leaves_mode = i % 5 == 1;
    row.mobility.keeps_relations = i % 7 != 2;
    if (i % 4 == 1) {
      row.mobility.without_relations = engine::MotionFigures{i % 32, (i / 3) % 4, (i / 5) % 4};
    }
    MechanismRow back = row;
    back.mobility = {};
    UnpackMotionCode(PackMotionCode(row), back);
    ASSERT_EQ(back.mobility, row.mobility) << "row " << i;
    insert.Bind(1, i).Bind(2, PackMechanismCode(row, row.joints)).Bind(3, PackMotionCode(row)).Run();
    decided.push_back(row.mobility.decided);
    leaves.push_back(row.mobility.leaves_mode);
    keeps.push_back(row.mobility.keeps_relations);
    without.push_back(row.mobility.without_relations);
  }
  Statement select(db,
                   "SELECT finite_decided, leaves_mode, keeps_relations, dof_without_relations, "
                   "label_without_relations FROM mechanisms_readable ORDER BY id");
  for (std::size_t i = 0; i < decided.size(); ++i) {
    ASSERT_TRUE(select.Step());
    EXPECT_EQ(select.ColumnInt(0), decided[i] ? 1 : 0);
    EXPECT_EQ(select.ColumnInt(1), leaves[i] ? 1 : 0);
    EXPECT_EQ(select.ColumnInt(2), keeps[i] ? 1 : 0);
    if (without[i]) {
      EXPECT_EQ(select.ColumnInt(3), without[i]->dof);
      EXPECT_EQ(select.ColumnText(4), engine::MotionLabel(without[i]->t, without[i]->r));
    } else {
      EXPECT_TRUE(select.ColumnIsNull(3));
      EXPECT_TRUE(select.ColumnIsNull(4));
    }
  }
}

TEST(CatalogRowCodec, DegeneracyRoundTripsAndTheViewListsAsTheSummaryDoes) {
  // Every combination of the fields the listing reads: dof 0 or not, the POC
  // status (a generic geometry or undecided-geometry), decided,
  // the three classes, degeneracy not looked for, none, or each mask. The
  // view's listed and hidden_reason must be engine::MechanismSummary::
  // Listing's, and its degeneracy the kind names of the mask.
  Database db(":memory:");
  ApplySchema(db);
  Statement insert(db, "INSERT INTO mechanisms (id, leg_ref, code, motion) VALUES (?1, 1, ?2, ?3)");
  Statement select(db,
                   "SELECT listed, hidden_reason, degeneracy FROM mechanisms_readable "
                   "WHERE id = ?1");
  std::mt19937 random(55);
  int id = 0;
  int listed = 0;
  for (int dof : {0, 2}) {
   for (PocStatus status : {PocStatus::kDecided, PocStatus::kUndecidedGeometry}) {
    for (bool decided : {true, false}) {
      for (int mobility_class = 0; mobility_class < 3; ++mobility_class) {
        for (int kinds = -1; kinds < 16; ++kinds) {
          MechanismRow row = RandomRow(random);
          row.dof = dof;
          row.status = status;
          row.mobility.instantaneous_dof = std::max(dof, row.mobility.instantaneous_dof);
          row.mobility.decided = decided;
          row.mobility.mobility_class = static_cast<MobilityClass>(mobility_class);
          if (kinds >= 0) row.degeneracy = DegeneracyRow{static_cast<std::uint8_t>(kinds)};
          MechanismRow back = row;
          back.degeneracy.reset();
          UnpackMotionCode(PackMotionCode(row), back);
          ASSERT_EQ(back.degeneracy, row.degeneracy) << "kinds " << kinds;
          insert.Bind(1, ++id)
              .Bind(2, PackMechanismCode(row, row.joints))
              .Bind(3, PackMotionCode(row))
              .Run();
          select.Bind(1, id);
          ASSERT_TRUE(select.Step());
          const engine::HiddenReason reason = row.Listing();
          EXPECT_EQ(select.ColumnInt(0), reason == engine::HiddenReason::kListed ? 1 : 0);
          EXPECT_EQ(select.ColumnOptionalText(1).value_or("listed"),
                    engine::HiddenReasonName(reason));
          std::string names;
          for (const std::string& name : engine::DegeneracyKindNames(static_cast<std::uint8_t>(
                   kinds < 0 ? 0 : kinds))) {
            names += (names.empty() ? "" : ", ") + name;
          }
          EXPECT_EQ(select.ColumnOptionalText(2).value_or("NULL"),
                    kinds < 0 ? "NULL" : kinds == 0 ? "none" : names)
              << kinds;
          select.Reset();
          listed += reason == engine::HiddenReason::kListed;
        }
      }
    }
   }
  }
  // Listed: dof 2, a generic geometry, decided, regular, and degeneracy not
  // looked for or none.
  EXPECT_EQ(listed, 2);
}

TEST(CatalogRowCodec, ATypicalActuationFitsInThreeBytes) {
  // 3 legs, one motor per leg at joint 5, 200 schemes: positions form, below
  // 2^23 (SQLite's 3-byte integers).
  MechanismRow row = testing::Mechanism({1, 1, 1}, 3, 3, 0, {3, 3});
  row.actuation = ActuationRow{true, 200, (1u << 4) | (1u << 10) | (1u << 16)};
  EXPECT_LT(*PackActuationCode(row), std::int64_t{1} << 23);
}

TEST(CatalogRowCodec, LegMatrixTextIsCompactJson) {
  // legs.matrix is compared as text (a lookup by --name): the writer's form
  // is the compact JSON of the matrix.
  const std::vector<std::vector<int>> matrices[] = {
      {{8}}, {{8, 1}, {1, 9}}, {{8, 2, 0}, {2, 8, 12}, {0, 12, 9}}};
  for (const auto& matrix : matrices) {
    EXPECT_EQ(LegMatrixText(matrix), nlohmann::json(matrix).dump());
  }
  EXPECT_EQ(LegMatrixText({{8, 1}, {1, 9}}), "[[8,1],[1,9]]");
}

TEST(CatalogRowCodec, LegSetJsonRoundTrips) {
  const std::vector<std::int64_t> legs = {7, 7, 7, 12};
  EXPECT_EQ(FormatLegSet(legs), "[7,7,7,12]");
  EXPECT_EQ(ParseLegSet("[7,7,7,12]"), legs);
  EXPECT_EQ(ParseLegSet(" [ 7, 7 ,7,12 ] "), legs);
  for (const char* bad : {"", "[]", "[1,", "[1,,2]", "1,2", "[1,2]x", "[-1]", "[a]"}) {
    EXPECT_THROW(ParseLegSet(bad), Error) << bad;
  }
}

}  // namespace
}  // namespace pocsynth::catalog
