// The round-trip oracle: printed chain and closed matrix read back.
#include "tests/fuzz/leg_round_trip.h"

#include <cstdio>
#include <cstdlib>
#include <string>

#include "engine/error.h"
#include "engine/model/leg_closure.h"
#include "engine/notation/chain_notation.h"

namespace pocsynth::fuzz {

namespace {

[[noreturn]] void Fail(const std::string& what, const std::string& detail) {
  std::fprintf(stderr, "pocsynth fuzz: round trip broken: %s: %s\n", what.c_str(),
               detail.c_str());
  std::abort();
}

}  // namespace

void CheckLegRoundTrips(const engine::Closure& leg) {
  using engine::OperatorStyle;
  const engine::TopologyMatrix matrix = engine::ClosedMatrix(leg);
  std::string step = "printing";
  try {
    for (OperatorStyle style : {OperatorStyle::kAscii, OperatorStyle::kUnicode}) {
      step = "printing";
      const std::string printed = engine::PrintChain(leg, style);
      step = "reading back '" + printed + "'";
      const engine::Closure again = engine::CloseLeg(engine::ParseChain(printed, "printed"));
      if (engine::ClosedMatrix(again) != matrix) Fail(step, "closes to another matrix");
    }
    step = "reading back the closed matrix";
    engine::LegSpec from_matrix = engine::LegFromMatrix(matrix, "closed");
    if (engine::ClosedMatrix(engine::CloseLeg(from_matrix)) != matrix) {
      // One code per pair cannot carry a coplanarity that a stronger code
      // hides (mechanism-format.md: "the engine keeps them all"), and it can
      // matter (an axis is in one plane class). Then the display codes plus
      // the hidden coplanarities must give the matrix back; else a finding.
      step = "reading back the closed matrix with its hidden coplanarities";
      for (int i = 0; i < leg.size(); ++i) {
        for (int j = i + 1; j < leg.size(); ++j) {
          if (leg.Coplanar(i, j) && leg.DisplayCode(i, j) != engine::Relation::kCoplanar) {
            from_matrix.clauses.push_back({i, j, engine::Relation::kCoplanar, "hidden"});
          }
        }
      }
      if (engine::ClosedMatrix(engine::CloseLeg(from_matrix)) != matrix) {
        Fail(step, "closes to another matrix");
      }
    }
  } catch (const Error& e) {
    Fail(step, e.what());
  }
}

}  // namespace pocsynth::fuzz
