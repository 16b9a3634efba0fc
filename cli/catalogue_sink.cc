// Catalogue rows from analysed items, and the committing writer stage.
#include "cli/catalogue_sink.h"

#include <algorithm>

#include <nlohmann/json.hpp>

#include "catalog/row_codec.h"
#include "engine/actuation.h"

namespace pocsynth::cli {

// The catalogue's base-mounted test (SQL) and the engine's read the same
// first joints of the packed scheme.
static_assert(engine::IsBaseMounted(catalog::actuation_bits::kFirstJointsMask) &&
              !engine::IsBaseMounted(catalog::actuation_bits::kFirstJointsMask << 1));

std::vector<std::int64_t> AddJobLegs(catalog::CatalogueWriter& writer,
                                     const enumerate::JobLegs& legs) {
  std::vector<std::int64_t> ids;
  ids.reserve(legs.generated.size());
  for (std::size_t i = 0; i < legs.generated.size(); ++i) {
    const auto& leg = legs.generated[i];
    catalog::LegRow row;
    row.joints = leg.joint_count;
    row.matrix = nlohmann::json(leg.matrix).dump();
    row.chain = leg.chain;
    row.t = leg.t;
    row.r = leg.r;
    row.leg_invariant = leg.leg_invariant;
    ids.push_back(writer.AddLeg(row));
  }
  return ids;
}

catalog::MechanismRow RowOf(const enumerate::AnalysedItem& item,
                            const std::vector<std::int64_t>& leg_ids) {
  catalog::MechanismRow row;
  for (int l = 0; l < item.item.leg_count; ++l) row.legs.push_back(leg_ids[item.item.legs[l]]);
  row.base = item.item.base;
  row.platform = item.item.platform;
  row.dof = item.dof;
  row.t = item.t;
  row.r = item.r;
  for (int j = 0; j < item.loop_count; ++j) row.loop_xi.push_back(item.xi[j]);
  row.status = item.status;
  row.mobility.mobility_class = item.mobility_class;
  row.mobility.instantaneous_dof = item.instantaneous_dof;
  row.mobility.instantaneous_t = item.instantaneous_t;
  row.mobility.instantaneous_r = item.instantaneous_r;
  row.mobility.internal_dof = item.internal_dof;
  row.mobility.pure = item.pure;
  row.mobility.decided = item.finite_decided;
  row.mobility.leaves_mode = item.leaves_mode;
  row.mobility.keeps_relations = item.keeps_relations;
  if (item.numeric_run) {
    catalog::NumericRow numeric;
    numeric.dof = item.numeric_dof;
    numeric.t = item.numeric_t;
    numeric.r = item.numeric_r;
    numeric.full_cycle = item.full_cycle;
    numeric.agrees = item.agrees;
    numeric.compared = item.compared;
    numeric.status = item.numeric_status;
    row.numeric = numeric;
  }
  if (item.actuation_run) {
    catalog::ActuationRow actuation;
    actuation.decided = item.actuation_decided;
    actuation.schemes = std::min(item.schemes, catalog::kMaxStoredSchemes);
    actuation.best = item.best_scheme;
    row.actuation = actuation;
  }
  return row;
}

void CatalogueSink::WriteBatch(const std::vector<enumerate::AnalysedItem>& items, std::uint64_t,
                               std::uint64_t end) {
  for (const auto& item : items) writer_.AddMechanism(RowOf(item, leg_ids_));
  // Large transactions for throughput, but never more than a second of work
  // at risk: the resume point moves with every commit.
  if (writer_.pending_mechanisms() >= kRowsPerCommit ||
      std::chrono::steady_clock::now() - last_commit_ > kMaxCommitDelay) {
    Commit(end);
  }
  end_ = end;
}

void CatalogueSink::Commit(std::uint64_t end) {
  writer_.CommitBatch(static_cast<std::int64_t>(end));
  last_commit_ = std::chrono::steady_clock::now();
}

}  // namespace pocsynth::cli
