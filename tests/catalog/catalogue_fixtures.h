// Shared fixtures of the catalogue tests: temporary files, sample legs and
// rows, a seeded synthetic catalogue.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "catalog/catalogue_rows.h"
#include "catalog/catalogue_writer.h"

namespace pocsynth::catalog::testing {

/// A fresh directory under the system temp dir, removed with its content.
class TempDir {
 public:
  TempDir() {
    static int counter = 0;
    path_ = std::filesystem::temp_directory_path() /
            ("pocsynth_catalog_test_" + std::to_string(::getpid()) + "_" +
             std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  std::string File(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

inline LegRow Leg(int joints, std::string matrix, std::string chain, int t, int r,
                  bool leg_invariant = true) {
  LegRow leg;
  leg.joints = joints;
  leg.matrix = std::move(matrix);
  leg.chain = std::move(chain);
  leg.t = t;
  leg.r = r;
  leg.leg_invariant = leg_invariant;
  return leg;
}

/// The 3-RRC family's leg R||R||R||P (POC 3T1R).
inline LegRow RrrpLeg() {
  return Leg(4, "[[8,1,1,1],[1,8,1,1],[1,1,8,1],[1,1,1,9]]", "R||R||R||P", 3, 1);
}
/// The Tricept's U-P-S leg, canonical chain R_|_R-P-R*R*R (POC 3T3R).
inline LegRow UpsLeg() {
  return Leg(6,
             "[[8,2,0,0,0,0],[2,8,0,0,0,0],[0,0,9,0,0,0],[0,0,0,8,4,4],[0,0,0,4,8,4],"
             "[0,0,0,4,4,8]]",
             "R_|_R-P-R*R*R", 3, 3);
}
/// The Tricept's passive leg R_|_R_|_P.
inline LegRow RrpLeg() { return Leg(3, "[[8,2,2],[2,8,2],[2,2,9]]", "R_|_R_|_P", 1, 2); }
/// Tsai's UPU leg, not leg-invariant.
inline LegRow TsaiLeg() {
  return Leg(5,
             "[[8,2,0,0,1],[2,8,0,1,0],[0,0,9,0,0],[0,1,0,8,2],[1,0,0,2,8]]",
             "R_|_R-P-R_|_R; 1||5; 2||4", 3, 3, false);
}

inline MechanismRow Mechanism(std::vector<std::int64_t> legs, int dof, int t, int r,
                              std::vector<int> loop_xi,
                              engine::ArrangementPreset base = engine::ArrangementPreset::kGeneral,
                              engine::ArrangementPreset platform =
                                  engine::ArrangementPreset::kGeneral) {
  MechanismRow row;
  row.legs = std::move(legs);
  row.dof = dof;
  row.t = t;
  row.r = r;
  row.loop_xi = std::move(loop_xi);
  row.base = base;
  row.platform = platform;
  return row;
}

inline NumericRow Agreeing(const MechanismRow& row) {
  NumericRow numeric;
  numeric.dof = row.dof;
  numeric.t = row.t;
  numeric.r = row.r;
  numeric.full_cycle = true;
  numeric.agrees = true;
  return numeric;
}

/// A seeded generator of plausible rows over `leg_ids`: k = 2..6 copies of
/// one leg, 1 in 8 with mixed legs (from a pool of 100 leg sets, as a
/// target-driven synthesis reuses its leg combinations), every preset pair,
/// the numeric check on each row, 1 in 50 disagreeing.
class SyntheticRows {
 public:
  SyntheticRows(std::vector<std::int64_t> leg_ids, std::uint32_t seed)
      : leg_ids_(std::move(leg_ids)), random_(seed) {
    for (int i = 0; i < 100; ++i) {
      std::vector<std::int64_t> legs(Uniform(2, 6), AnyLeg());
      legs.back() = AnyLeg();
      if (legs.back() != legs.front()) mixed_.push_back(std::move(legs));
    }
  }

  MechanismRow Next() {
    MechanismRow row;
    if (Uniform(0, 7) == 0) {
      row.legs = mixed_[Uniform(0, static_cast<int>(mixed_.size()) - 1)];
    } else {
      row.legs.assign(Uniform(2, 6), AnyLeg());
    }
    const int k = row.leg_count();
    row.base = static_cast<engine::ArrangementPreset>(Uniform(0, 4));
    row.platform = static_cast<engine::ArrangementPreset>(Uniform(0, 4));
    row.t = Uniform(0, 3);
    row.r = Uniform(0, 3);
    row.dof = Uniform(0, 6);
    for (int j = 0; j + 1 < k; ++j) row.loop_xi.push_back(Uniform(1, 6));
    row.status = Uniform(0, 19) == 0 ? PocStatus::kUndecidedGeometry : PocStatus::kDecided;
    row.numeric = Agreeing(row);
    if (Uniform(0, 49) == 0) {
      row.numeric->dof = Uniform(0, 6);
      row.numeric->t = Uniform(0, 3);
      row.numeric->agrees = false;
      row.numeric->full_cycle = Uniform(0, 1) == 1;
      row.numeric->status = static_cast<NumericStatus>(Uniform(0, 3));
    }
    // Mostly regular, as enumerated rows are; the other classes and an
    // undecided finite analysis now and then.
    row.mobility.mobility_class = static_cast<MobilityClass>(Uniform(0, 9) < 8 ? 0 : Uniform(1, 2));
    row.mobility.instantaneous_dof = row.dof + (row.mobility.mobility_class == MobilityClass::kRegular ? 0 : Uniform(0, 3));
    row.mobility.instantaneous_t = row.t;
    row.mobility.instantaneous_r = row.r;
    row.mobility.internal_dof = Uniform(0, 9) == 0 ? Uniform(1, 3) : 0;
    row.mobility.pure = Uniform(0, 3) == 0;
    row.mobility.decided = Uniform(0, 49) != 0;
    if (row.dof > 0) {
      // Checked with the numeric check: a scheme count and a best scheme of
      // one joint per leg among the first three, as enumerated rows have.
      ActuationRow actuation;
      actuation.schemes = Uniform(1, 150);
      for (int l = 0; l < k; ++l) actuation.best |= std::uint64_t{1} << (6 * l + Uniform(0, 2));
      row.actuation = actuation;
      // Degenerate geometry is looked for on every mobile row; about half of
      // the 3-leg, 5-joint catalogue's mobile rows have some (463 233 of
      // 895 440), most often idle joints.
      row.degeneracy = DegeneracyRow{static_cast<std::uint8_t>(
          Uniform(0, 1) == 0 ? 0 : (Uniform(0, 3) == 0 ? Uniform(1, 15) : 8))};
    }
    return row;
  }

 private:
  std::int64_t AnyLeg() { return leg_ids_[Uniform(0, static_cast<int>(leg_ids_.size()) - 1)]; }
  int Uniform(int low, int high) {
    return std::uniform_int_distribution<int>(low, high)(random_);
  }

  std::vector<std::int64_t> leg_ids_;
  std::mt19937 random_;
  std::vector<std::vector<std::int64_t>> mixed_;
};

/// Adds `count` distinct synthetic legs with 1..6 joints; returns their ids.
inline std::vector<std::int64_t> AddSyntheticLegs(CatalogueWriter& writer, int count) {
  std::vector<std::int64_t> ids;
  for (int i = 0; i < count; ++i) {
    const int joints = 1 + i % 6;
    ids.push_back(writer.AddLeg(Leg(joints, "[[synthetic," + std::to_string(i) + "]]",
                                    "R-" + std::to_string(i), i % 4, (i / 4) % 4)));
  }
  return ids;
}

}  // namespace pocsynth::catalog::testing
