// Formatting of analysis results; no analysis happens here.
#include "cli/analysis_report.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "engine/model/leg_closure.h"
#include "engine/notation/chain_notation.h"
#include "engine/analysis/engine_agreement.h"

namespace pocsynth::cli {

std::string WithoutRelationsText(int dof, int t, int r) {
  return fmt::format("without its declared relations it moves as {}, DOF {}, breaking them",
                     engine::MotionLabel(t, r), dof);
}

nlohmann::json WithoutRelationsJson(int dof, int t, int r) {
  return {{"dof", dof}, {"t", t}, {"r", r}, {"label", engine::MotionLabel(t, r)}};
}

namespace {

using engine::Mechanism;
using engine::PocResult;

std::string DirectionsText(const std::vector<std::string>& refs) {
  return refs.empty() ? "any" : fmt::format("{}", fmt::join(refs, ", "));
}

std::string PlatformPocText(const PocResult& poc) {
  std::string text = poc.label;
  if (poc.t == 0 && poc.r == 0) return text + " (immobile platform)";
  if (!engine::FiniteIsFirstOrder(poc.mobility)) {
    return text + " (directions of the finite motion not named)";
  }
  return fmt::format("{}: {}", text,
                     MotionDirectionsText(poc.t, poc.r, poc.translations, poc.rotations));
}

nlohmann::json MobilityJson(const engine::FiniteMobility& mobility) {
  nlohmann::json out = {{"class", engine::MobilityClassName(mobility.mobility_class)},
                        {"instantaneous",
                         {{"dof", mobility.instantaneous_dof},
                          {"t", mobility.instantaneous_t},
                          {"r", mobility.instantaneous_r},
                          {"label", engine::MotionLabel(mobility.instantaneous_t,
                                                        mobility.instantaneous_r)}}},
                        {"internal_dof", mobility.internal_dof},
                        {"pure", mobility.pure},
                        {"method", engine::FiniteMethodName(mobility.method)},
                        {"decided", mobility.decided},
                        {"keeps_relations", mobility.keeps_relations},
                        {"leaves_mode", mobility.leaves_mode}};
  if (mobility.without_relations) {
    const auto& w = *mobility.without_relations;
    out["without_relations"] = WithoutRelationsJson(w.dof, w.t, w.r);
  }
  if (!mobility.detail.empty()) out["detail"] = mobility.detail;
  return out;
}

// What the loop closure alone does to the declared relations, where its
// motion breaks one: the declared topology (the figures) cannot move, or moves
// while the mechanism could leave that motion here; and the closure's own
// motion where it differs.
std::string RelationsText(const engine::FiniteMobility& m) {
  std::string text;
  if (m.decided && !m.keeps_relations) {
    text = fmt::format(
        "Declared relations: no motion keeps them ({} on the closure's motion); the declared "
        "topology is rigid, no type\n",
        m.detail);
  } else if (m.leaves_mode) {
    text = fmt::format(
        "Declared relations: the result is the motion that keeps them; the mechanism can leave "
        "it here ({} on another motion)\n",
        m.detail);
  }
  if (m.without_relations) {
    const auto& w = *m.without_relations;
    std::string sentence = WithoutRelationsText(w.dof, w.t, w.r);
    sentence[0] = 'W';
    text += sentence + "\n";
  }
  return text;
}

// "DOF 0 (rigid); shaky: 3 instantaneous DOF, 1T2R, at this configuration
// only": the finite figure first, the first-order one beside it when the
// configuration is not regular.
std::string DofText(const PocResult& poc) {
  const engine::FiniteMobility& m = poc.mobility;
  std::string text = fmt::format("{}", poc.dof);
  if (poc.dof == 0) text += " (rigid)";
  if (m.mobility_class != engine::MobilityClass::kRegular) {
    text += fmt::format("; {}: {} instantaneous DOF, {}, {}",
                        engine::MobilityClassName(m.mobility_class), m.instantaneous_dof,
                        engine::MotionLabel(m.instantaneous_t, m.instantaneous_r),
                        m.mobility_class == engine::MobilityClass::kShaky
                            ? "at this configuration only (infinitesimal motion)"
                            : "at this singular configuration only");
  }
  return text;
}

std::string MotionText(const PocResult& poc) {
  const engine::FiniteMobility& m = poc.mobility;
  if (poc.dof == 0) return "";
  std::vector<std::string> parts;
  parts.push_back(m.pure ? "pure (a displacement subgroup)"
                         : "not pure (coupled, parasitic motions)");
  if (m.internal_dof > 0) {
    parts.push_back(fmt::format("{} internal DOF (leg motions with the platform still)",
                                m.internal_dof));
  }
  return fmt::format("Motion: {}\n", fmt::join(parts, "; "));
}

}  // namespace

std::string MotionDirectionsText(int t, int r, const engine::OutputDirections& translations,
                                 const engine::OutputDirections& rotations) {
  std::vector<std::string> parts;
  // A single "⊥X" (the plane normal to axis X, or the normal of a named
  // plane) reads "t ⊥ X": the directions perpendicular to X.
  const auto part = [](const char* symbol, const std::vector<std::string>& refs) {
    const std::string normal = "\u22a5";
    if (refs.size() == 1 && refs[0].rfind(normal, 0) == 0) {
      return fmt::format("{} {} {}", symbol, normal, refs[0].substr(normal.size()));
    }
    return fmt::format("{} || {}", symbol, DirectionsText(refs));
  };
  if (t > 0) parts.push_back(part("t", translations.refs));
  if (r > 0) parts.push_back(part("r", rotations.refs));
  return fmt::format("{}", fmt::join(parts, "; "));
}

nlohmann::json ReportJson(const Mechanism& mechanism, const PocResult& poc,
                          const engine::NumericResult* numeric) {
  nlohmann::json out;
  out["name"] = mechanism.name();
  out["dof"] = poc.dof;
  out["poc"] = {{"t", poc.t},
                {"r", poc.r},
                {"label", poc.label},
                {"translations", poc.translations.refs},
                {"rotations", poc.rotations.refs}};
  out["legs"] = nlohmann::json::array();
  for (int l = 0; l < mechanism.leg_count(); ++l) {
    const engine::Closure leg = engine::CloseLeg(mechanism.leg(l));
    const engine::LegPoc& leg_poc = poc.legs[l];
    nlohmann::json subchains = nlohmann::json::array();
    for (const auto& chain : leg_poc.subchains) {
      subchains.push_back({{"type", engine::SubChainName(chain.kind)},
                           {"first", chain.first + 1},
                           {"joints", chain.length}});
    }
    out["legs"].push_back(
        {{"leg", l + 1},
         {"joints", mechanism.joint_count(l)},
         {"chain", engine::PrintChain(leg)},
         {"matrix", engine::ClosedMatrix(leg)},
         {"poc",
          {{"t", leg_poc.xi_t()},
           {"r", leg_poc.xi_r()},
           {"label", engine::MotionLabel(leg_poc.xi_t(), leg_poc.xi_r())},
           {"matrix", {leg_poc.matrix.t, leg_poc.matrix.r}}}},
         {"subchains", subchains}});
  }
  out["loops"] = nlohmann::json::array();
  for (std::size_t j = 0; j < poc.loops.size(); ++j) {
    out["loops"].push_back({{"loop", j + 1},
                            {"xi", poc.loops[j].xi()},
                            {"xi_t", poc.loops[j].xi_t},
                            {"xi_r", poc.loops[j].xi_r}});
  }
  out["overconstraints"] = poc.overconstraints;
  out["status"] = engine::PocStatusName(poc.status);
  out["mobility"] = MobilityJson(poc.mobility);
  if (numeric != nullptr) {
    out["numeric"] = {{"dof", numeric->dof},
                      {"mobility", MobilityJson(numeric->finite)},
                      {"t", numeric->t},
                      {"r", numeric->r},
                      {"label", numeric->label},
                      {"full_cycle", numeric->full_cycle},
                      {"agrees", engine::EnginesAgree(poc, *numeric)},
                      {"compared", engine::EnginesComparable(poc, *numeric)},
                      {"verdict", engine::VerdictText(engine::VerdictOf(
                                      engine::EnginesComparable(poc, *numeric),
                                      engine::EnginesAgree(poc, *numeric)))},
                      {"status", engine::NumericStatusName(numeric->status)},
                      {"loops", numeric->loops},
                      {"seed", numeric->seed}};
    if (!numeric->detail.empty()) out["numeric"]["detail"] = numeric->detail;
  }
  return out;
}

std::string ReportText(const Mechanism& mechanism, const PocResult& poc,
                       const engine::NumericResult* numeric, const ParasiticReport* parasitic) {
  std::string text;
  if (!mechanism.name().empty()) text += fmt::format("{}\n", mechanism.name());
  text += fmt::format("DOF: {}\n", DofText(poc));
  text += fmt::format("POC: {}\n", PlatformPocText(poc));
  text += MotionText(poc);
  if (parasitic != nullptr) text += ParasiticText(*parasitic);
  if (!poc.mobility.decided) {
    text += fmt::format("Finite mobility undecided ({}): the figures are first-order\n",
                        poc.mobility.detail);
  }
  text += RelationsText(poc.mobility);
  for (int l = 0; l < mechanism.leg_count(); ++l) {
    const engine::Closure leg = engine::CloseLeg(mechanism.leg(l));
    const engine::LegPoc& leg_poc = poc.legs[l];
    text += fmt::format("  leg {}: {}  POC {}  M = [{}; {}]\n", l + 1,
                        engine::CompactChain(engine::PrintChain(leg)),
                        engine::MotionLabel(leg_poc.xi_t(), leg_poc.xi_r()),
                        fmt::join(leg_poc.matrix.t, " "), fmt::join(leg_poc.matrix.r, " "));
  }
  for (std::size_t j = 0; j < poc.loops.size(); ++j) {
    text += fmt::format("  loop {}: xi = {} (xi_t = {}, xi_r = {})\n", j + 1, poc.loops[j].xi(),
                        poc.loops[j].xi_t, poc.loops[j].xi_r);
  }
  text += fmt::format("Overconstraints: {} (first order: 6 per loop less its xi)\n",
                      poc.overconstraints);
  if (poc.status != engine::PocStatus::kDecided) {
    text += fmt::format("Status: {} (the rules could not decide this result)\n",
                        engine::PocStatusName(poc.status));
  }
  if (numeric != nullptr) {
    text += fmt::format("Numeric check: DOF {}, {}, {} ({}, {}){}\n", numeric->dof,
                        numeric->label,
                        engine::MobilityClassName(numeric->finite.mobility_class),
                        numeric->full_cycle ? "full-cycle" : "not full-cycle",
                        engine::NumericStatusName(numeric->status),
                        numeric->detail.empty() ? "" : ": " + numeric->detail);
    // The words of engine::VerdictText, as `query` prints them.
    const engine::Verdict verdict = engine::VerdictOf(engine::EnginesComparable(poc, *numeric),
                                                      engine::EnginesAgree(poc, *numeric));
    std::string words = engine::VerdictText(verdict);
    words[0] = 'E';
    if (verdict == engine::Verdict::kNotCompared) {
      text += fmt::format("{}: {}.\n", words, engine::NotComparedReason(poc, *numeric));
    } else if (verdict == engine::Verdict::kAgree) {
      text += words + ".\n";
    } else {
      text += fmt::format("{}: POC says DOF {} {}, the screw check DOF {} {}\n", words, poc.dof,
                          poc.label, numeric->dof, numeric->label);
    }
  }
  return text;
}

}  // namespace pocsynth::cli
