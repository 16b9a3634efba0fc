// Catalogue rows from analysed items, and the committing writer stage.
#include "catalog/enumeration_sink.h"

#include "catalog/row_codec.h"
#include "engine/analysis/actuation.h"

namespace pocsynth::catalog {

// The catalogue's base-mounted test (SQL) and the engine's read the same
// first joints of the packed scheme.
static_assert(engine::IsBaseMounted(actuation_bits::kFirstJointsMask) &&
              !engine::IsBaseMounted(actuation_bits::kFirstJointsMask << 1));

std::vector<std::int64_t> AddJobLegs(CatalogueWriter& writer, const enumerate::JobLegs& legs) {
  std::vector<std::int64_t> ids;
  ids.reserve(legs.generated.size());
  for (std::size_t i = 0; i < legs.generated.size(); ++i) {
    const auto& leg = legs.generated[i];
    LegRow row;
    row.joints = leg.joint_count;
    row.matrix = LegMatrixText(leg.matrix);
    row.chain = leg.chain;
    row.t = leg.t;
    row.r = leg.r;
    row.leg_invariant = leg.leg_invariant;
    ids.push_back(writer.AddLeg(row));
  }
  return ids;
}

MechanismRow RowOf(const enumerate::AnalysedItem& item, const std::vector<std::int64_t>& leg_ids) {
  MechanismRow row;
  for (int l = 0; l < item.item.leg_count; ++l) row.legs.push_back(leg_ids[item.item.legs[l]]);
  row.base = item.item.base;
  row.platform = item.item.platform;
  row.summary() = item.summary;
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

}  // namespace pocsynth::catalog
