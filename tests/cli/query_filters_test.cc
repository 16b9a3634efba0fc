// `pocsynth query` filters, the default hiding, type grouping, and the round
// trips through `analyze --db --id` and `analyze --mechanism`, on the 3-leg,
// 4-joint catalogue (built once per pocsynth binary, a few seconds).
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <functional>
#include <tuple>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "catalog/catalogue_reader.h"
#include "catalog/database.h"
#include "catalog/statement.h"
#include "engine/model/leg_closure.h"
#include "engine/model/mechanism.h"
#include "engine/notation/chain_notation.h"
#include "engine/notation/mechanism_notation.h"
#include "tests/support/run_command.h"

namespace pocsynth {
namespace {

using testing::RunPocsynth;
using testing::ShellQuote;

class QueryFiltersTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // One catalogue per pocsynth binary, shared by the test processes that
    // ctest starts (one per test): built under a lock next to the binary,
    // stamped with the binary's size and time, rebuilt when they change.
    dir_ = new std::filesystem::path(std::filesystem::path(POCSYNTH_BINARY).parent_path() /
                                     "query_filters_catalogue");
    std::filesystem::create_directories(*dir_);
    const auto binary = std::filesystem::path(POCSYNTH_BINARY);
    const std::string stamp =
        std::to_string(std::filesystem::file_size(binary)) + " " +
        std::to_string(std::filesystem::last_write_time(binary).time_since_epoch().count());
    const int lock = ::open((*dir_ / "lock").c_str(), O_CREAT | O_RDWR, 0644);
    ASSERT_GE(lock, 0);
    ::flock(lock, LOCK_EX);
    std::string stored;
    {
      std::ifstream in(*dir_ / "stamp");
      std::getline(in, stored);
    }
    // The whole listing is read once per catalogue too (a JSON file beside
    // it): each ctest process would otherwise list every row again.
    const std::filesystem::path all_file = *dir_ / "all.json";
    if (stored != stamp || !std::filesystem::exists(Db()) || !std::filesystem::exists(all_file)) {
      for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(Db() + suffix);
      std::filesystem::remove(*dir_ / "stamp");
      const auto run =
          RunPocsynth("enumerate --db " + ShellQuote(Db()) + " --legs 3 --max-joints 4");
      const auto all = run.status == 0 ? RunPocsynth("query --db " + ShellQuote(Db()) +
                                                     " --all --json")
                                       : run;
      if (run.status == 0 && all.status == 0) {
        std::ofstream(all_file) << all.out;
        std::ofstream(*dir_ / "stamp") << stamp << "\n";
      }
      ::flock(lock, LOCK_UN);
      ::close(lock);
      ASSERT_EQ(run.status, 0) << run.err;
      ASSERT_EQ(all.status, 0) << all.err;
    } else {
      ::flock(lock, LOCK_UN);
      ::close(lock);
    }
    std::ifstream in(all_file);
    all_ = new nlohmann::json(nlohmann::json::parse(in));
  }
  static void TearDownTestSuite() {
    delete dir_;
    delete all_;
  }
  static std::string Db() { return (*dir_ / "c4.db").string(); }
  static nlohmann::json Query(const std::string& args) {
    const auto result = RunPocsynth("query --db " + ShellQuote(Db()) + " " + args + " --json");
    EXPECT_EQ(result.status, 0) << args << ": " << result.err;
    return nlohmann::json::parse(result.out);
  }
  static std::set<std::int64_t> Ids(const nlohmann::json& rows) {
    std::set<std::int64_t> ids;
    for (const auto& row : rows) ids.insert(row["id"].get<std::int64_t>());
    return ids;
  }
  // The row of `all_` with this notation (as query prints it); null if none.
  static const nlohmann::json* Row(const std::string& notation) {
    for (const auto& row : *all_) {
      if (row["notation"] == notation) return &row;
    }
    return nullptr;
  }

  static std::filesystem::path* dir_;
  static nlohmann::json* all_;
};

std::filesystem::path* QueryFiltersTest::dir_ = nullptr;
nlohmann::json* QueryFiltersTest::all_ = nullptr;

// Joint letters of a leg from its closed matrix's diagonal (8 = R, 9 = P).
std::string Letters(const nlohmann::json& leg) {
  std::string letters;
  const auto& m = leg["matrix"];
  for (std::size_t i = 0; i < m.size(); ++i) letters += m[i][i] == 8 ? 'R' : 'P';
  return letters;
}

TEST_F(QueryFiltersTest, DefaultListsOnlyMobileRowsFreeOfDegenerateGeometry) {
  const auto shown = Query("");
  ASSERT_GT(shown.size(), 1000u);
  EXPECT_LT(shown.size(), all_->size());
  bool rigid_stored = false;
  for (const auto& row : *all_) rigid_stored |= row["dof"] == 0;
  EXPECT_TRUE(rigid_stored);
  for (const auto& row : shown) EXPECT_GT(row["dof"].get<int>(), 0) << row["notation"];
  // The issue's two examples are stored, flagged by analyze, and hidden.
  for (const std::string notation : {"3-R-P-P-P", "3-R||R||R, base parallel, platform concurrent"}) {
    const nlohmann::json* row = Row(notation);
    ASSERT_NE(row, nullptr) << notation;
    EXPECT_GT((*row)["dof"].get<int>(), 0) << notation;
    EXPECT_EQ(Ids(shown).count((*row)["id"].get<std::int64_t>()), 0u) << notation;
    const auto analysed = RunPocsynth("analyze --json --mechanism " + ShellQuote(notation));
    ASSERT_EQ(analysed.status, 0) << analysed.err;
    EXPECT_FALSE(nlohmann::json::parse(analysed.out)["degenerate"].empty()) << notation;
  }
  // The planar 3-RRR is shown (stored under the first preset pair that gives
  // its closure).
  const nlohmann::json* planar = Row("3-R||R||R, platform parallel");
  ASSERT_NE(planar, nullptr);
  EXPECT_EQ(Ids(shown).count((*planar)["id"].get<std::int64_t>()), 1u);
}

TEST_F(QueryFiltersTest, TheViewsListedColumnIsTheDefaultListing) {
  // Plain SQL reproduces `query`: for each target motion, the rows of the
  // view with listed = 1 are the rows the default query lists, and every
  // row's JSON listed says whether the default listing has it.
  catalog::Database db(Db(), catalog::Database::Mode::kReadOnly);
  for (const std::string motion : {"3T", "3R", "1T2R", "2T1R", "3T1R"}) {
    catalog::Statement select(db,
                              "SELECT id FROM mechanisms_readable WHERE listed AND label = ?1 AND "
                              "legs = 3 ORDER BY id");
    select.Bind(1, std::string_view(motion));
    std::set<std::int64_t> by_sql;
    while (select.Step()) by_sql.insert(select.ColumnInt64(0));
    EXPECT_EQ(by_sql, Ids(Query("--poc " + motion + " --legs 3"))) << motion;
  }
  const std::set<std::int64_t> shown = Ids(Query(""));
  std::map<std::string, int> reasons;
  for (const auto& row : *all_) {
    const bool listed = row["listed"].get<bool>();
    EXPECT_EQ(listed, shown.count(row["id"].get<std::int64_t>()) == 1) << row["notation"];
    EXPECT_EQ(listed, row["hidden_reason"].is_null()) << row["notation"];
    if (!listed) ++reasons[row["hidden_reason"].get<std::string>()];
    // Degenerate geometry is looked for on every mobile row, and only there.
    EXPECT_EQ(row["degeneracy"].is_null(), row["dof"].get<int>() == 0) << row["notation"];
  }
  // Each reason hides some rows of this catalogue.
  for (const char* reason : {"rigid", "undecided", "not-regular", "degenerate"}) {
    EXPECT_GT(reasons[reason], 0) << reason;
  }
}

TEST_F(QueryFiltersTest, TheViewsNotationIsTheProgramsOnEveryRow) {
  // schema/catalogue.sql writes the notation in SQL; the reader prints it with
  // the one printer (engine::FormatMechanismNotation): the same text on every
  // row, and the display form reads back to the same legs.
  catalog::Database db(Db(), catalog::Database::Mode::kReadOnly);
  catalog::Statement select(db, "SELECT id, notation FROM mechanisms_readable ORDER BY id");
  catalog::CatalogueReader reader(Db());
  catalog::Filter every;
  every.order = catalog::Order::kId;
  std::size_t rows = 0;
  reader.ForEach(every, [&](const catalog::CatalogueEntry& entry) {
    ASSERT_TRUE(select.Step());
    ASSERT_EQ(select.ColumnInt64(0), entry.mechanism.id);
    EXPECT_EQ(select.ColumnText(1), entry.notation) << entry.mechanism.id;
    ++rows;
  });
  EXPECT_FALSE(select.Step());
  EXPECT_EQ(rows, all_->size());
}

TEST_F(QueryFiltersTest, DefaultHidesRowsThatAreNotRegular) {
  // Shaky rows are stored (v1 stored them as mobile) and hidden by default.
  const auto shown = Query("");
  const std::set<std::int64_t> shown_ids = Ids(shown);
  int shaky = 0;
  for (const auto& row : *all_) {
    if (row["mobility"]["class"] == "regular") continue;
    ++shaky;
    EXPECT_EQ(shown_ids.count(row["id"].get<std::int64_t>()), 0u) << row["notation"];
  }
  EXPECT_GT(shaky, 100);
  for (const auto& row : shown) EXPECT_EQ(row["mobility"]["class"], "regular") << row["notation"];
}

TEST_F(QueryFiltersTest, PureKeepsDisplacementSubgroupsOnly) {
  const auto pure = Query("--pure --all");
  ASSERT_GT(pure.size(), 100u);
  for (const auto& row : pure) EXPECT_TRUE(row["mobility"]["pure"].get<bool>()) << row["notation"];
  std::size_t stored_pure = 0;
  for (const auto& row : *all_) stored_pure += row["mobility"]["pure"].get<bool>();
  EXPECT_EQ(pure.size(), stored_pure);
  // The planar 3-RRR moves in the planar subgroup: pure; the 3-RPS-like
  // 1T2R rows are not.
  const nlohmann::json* planar = Row("3-R||R||R, platform parallel");
  ASSERT_NE(planar, nullptr);
  EXPECT_EQ(Ids(pure).count((*planar)["id"].get<std::int64_t>()), 1u);
  for (const auto& row : Query("--pure --poc 1T2R --all")) {
    ADD_FAILURE() << "a pure 1T2R row: " << row["notation"];  // no 1T2R subgroup exists
  }
}

// Issue 13: `--actuated base` lists only rows whose best scheme drives the
// first joint of every leg; the stored best scheme is a valid one that
// `analyze --actuated` confirms.
TEST_F(QueryFiltersTest, ActuatedBaseKeepsRowsWithMotorsOnTheBase) {
  // The issue's query (its first 100 rows: a full listing takes a minute
  // under the sanitizers).
  const auto base = Query("--actuated base --poc 3T --legs 3 --limit 100");
  ASSERT_EQ(base.size(), 100u);
  for (const auto& row : base) {
    ASSERT_EQ(row["actuation"]["status"], "decided") << row["notation"];
    EXPECT_EQ(row["actuation"]["best"], "1/1/1") << row["notation"];
    EXPECT_TRUE(row["actuation"]["base_mounted"].get<bool>());
  }
  // Exactly the rows whose best scheme is on the base, on one base preset
  // (a few hundred rows): every default row with such a best scheme is
  // listed, and some default rows have their best motors elsewhere.
  const auto on_coplanar = Query("--actuated base --poc 3T --legs 3 --base coplanar");
  std::set<std::int64_t> expected;
  std::size_t elsewhere = 0;
  for (const auto& row : Query("--poc 3T --legs 3 --base coplanar")) {
    const auto& a = row["actuation"];
    if (a["status"] == "decided" && a.value("schemes", 0) > 0) {
      if (a["best"] == "1/1/1") {
        expected.insert(row["id"].get<std::int64_t>());
      } else {
        ++elsewhere;
      }
    }
  }
  EXPECT_EQ(Ids(on_coplanar), expected);
  EXPECT_GT(expected.size(), 100u);
  EXPECT_GT(elsewhere, 0u);
  // `any` keeps only rows with a valid scheme.
  for (const auto& row : Query("--actuated any --limit 200")) {
    EXPECT_GT(row["actuation"]["schemes"].get<int>(), 0) << row["notation"];
  }
}

TEST_F(QueryFiltersTest, StoredBestSchemesAreValidWhenAnalysedAgain) {
  std::mt19937 random(20261217);
  std::vector<nlohmann::json> actuated;
  for (const auto& row : *all_) {
    if (row["actuation"]["status"] == "decided" && row["actuation"].value("schemes", 0) > 0) {
      actuated.push_back(row);
    }
  }
  ASSERT_GT(actuated.size(), 100u);
  std::uniform_int_distribution<std::size_t> pick(0, actuated.size() - 1);
  for (int n = 0; n < 10; ++n) {
    const auto& row = actuated[pick(random)];
    const std::string best = row["actuation"]["best"];
    const auto result = RunPocsynth("analyze --json --db " + ShellQuote(Db()) + " --id " +
                                    std::to_string(row["id"].get<std::int64_t>()) +
                                    " --actuated " + ShellQuote(best));
    ASSERT_EQ(result.status, 0) << result.err;
    const auto analysed = nlohmann::json::parse(result.out);
    EXPECT_TRUE(analysed["actuation"]["given"]["valid"].get<bool>()) << row["notation"] << " " << best;
    EXPECT_EQ(analysed["actuation"]["scheme_count"], row["actuation"]["schemes"]) << row["notation"];
    EXPECT_EQ(analysed["actuation"]["best"], best) << row["notation"];
  }
}

TEST_F(QueryFiltersTest, EachFilterHoldsAndRemovesSomething) {
  struct Case {
    std::string args;
    std::function<bool(const nlohmann::json&)> holds;
  };
  const std::vector<Case> cases = {
      {"--max-overconstraints 0", [](const auto& row) { return row["overconstraints"] <= 0; }},
      {"--max-joints 3",
       [](const auto& row) {
         return std::all_of(row["legs"].begin(), row["legs"].end(),
                            [](const auto& leg) { return leg["matrix"].size() <= 3; });
       }},
      {"--max-prismatic 1",
       [](const auto& row) {
         return std::all_of(row["legs"].begin(), row["legs"].end(), [](const auto& leg) {
           const std::string letters = Letters(leg);
           return std::count(letters.begin(), letters.end(), 'P') <= 1;
         });
       }},
      {"--leg-type RRRP",
       [](const auto& row) {
         return std::all_of(row["legs"].begin(), row["legs"].end(),
                            [](const auto& leg) { return Letters(leg) == "RRRP"; });
       }},
      {"--leg-type RRC",  // C reads as RP
       [](const auto& row) {
         return std::all_of(row["legs"].begin(), row["legs"].end(),
                            [](const auto& leg) { return Letters(leg) == "RRRP"; });
       }},
      {"--base coplanar", [](const auto& row) { return row["base"] == "coplanar"; }},
      {"--platform parallel", [](const auto& row) { return row["platform"] == "parallel"; }},
  };
  for (const auto& c : cases) {
    const auto rows = Query("--all " + c.args);
    ASSERT_FALSE(rows.empty()) << c.args;
    EXPECT_LT(rows.size(), all_->size()) << c.args;
    // The filter keeps exactly the rows of the whole catalogue that satisfy it.
    std::set<std::int64_t> expected;
    for (const auto& row : *all_) {
      if (c.holds(row)) expected.insert(row["id"].get<std::int64_t>());
    }
    EXPECT_EQ(Ids(rows), expected) << c.args;
  }
}

TEST_F(QueryFiltersTest, FiltersCombineAsTheIntersection) {
  const std::vector<std::string> parts = {"--poc 3T", "--max-prismatic 1", "--base coplanar",
                                          "--max-overconstraints 3"};
  std::set<std::int64_t> expected = Ids(Query(parts[0]));
  std::string combined = parts[0];
  for (std::size_t i = 1; i < parts.size(); ++i) {
    std::set<std::int64_t> next;
    const auto ids = Ids(Query(parts[i]));
    std::set_intersection(expected.begin(), expected.end(), ids.begin(), ids.end(),
                          std::inserter(next, next.begin()));
    expected = next;
    combined += " " + parts[i];
  }
  ASSERT_FALSE(expected.empty());
  EXPECT_EQ(Ids(Query(combined)), expected);
  // The limit counts the rows that pass every filter, in the same order.
  const auto limited = Query(combined + " --limit 2");
  const auto whole = Query(combined);
  ASSERT_EQ(limited.size(), std::min<std::size_t>(2, whole.size()));
  for (std::size_t i = 0; i < limited.size(); ++i) EXPECT_EQ(limited[i]["id"], whole[i]["id"]);
}

TEST_F(QueryFiltersTest, SimplestFirstIsTheDocumentedOrder) {
  // Fewest joints, fewest legs, fewest prismatic joints, fewest
  // overconstraints, agreeing full-cycle rows, general base, general
  // platform, id (catalog::Order::kSimplestFirst).
  const auto key = [](const nlohmann::json& row) {
    int prismatic = 0;
    for (const auto& leg : row["legs"]) {
      const std::string letters = Letters(leg);
      prismatic += static_cast<int>(std::count(letters.begin(), letters.end(), 'P'));
    }
    const bool good = row.contains("numeric") && row["numeric"]["agrees"] == true &&
                      row["numeric"]["full_cycle"] == true;
    return std::make_tuple(row["joints"].get<int>(), static_cast<int>(row["legs"].size()),
                           prismatic, row["overconstraints"].get<int>(), good ? 0 : 1,
                           row["base"] == "general" ? 0 : 1, row["platform"] == "general" ? 0 : 1,
                           row["id"].get<std::int64_t>());
  };
  for (const std::string filter : {"--poc 3T", "--poc 2T1R", "", "--all"}) {
    const auto rows = Query(filter);
    ASSERT_GT(rows.size(), 10u) << filter;
    for (std::size_t i = 1; i < rows.size(); ++i) {
      ASSERT_LT(key(rows[i - 1]), key(rows[i])) << filter << ": " << rows[i - 1]["notation"]
                                                << " before " << rows[i]["notation"];
    }
  }
  // The 3-RRC of the seed paper is among the 3T designs shown.
  bool rrc = false;
  for (const auto& row : Query("--poc 3T --legs 3 --leg-type RRRP --base coplanar")) {
    rrc |= row["legs"][0]["chain"] == "R||R||R||P";
  }
  EXPECT_TRUE(rrc);
}

TEST_F(QueryFiltersTest, GroupByTypeCountsTheRowsOfEachType) {
  const auto types = Query("--group-by type");
  const auto rows = Query("");
  ASSERT_FALSE(types.empty());
  std::int64_t total = 0;
  std::set<std::int64_t> row_ids = Ids(rows);
  for (const auto& type : types) {
    total += type["count"].get<std::int64_t>();
    EXPECT_EQ(row_ids.count(type["id"].get<std::int64_t>()), 1u);
  }
  EXPECT_EQ(total, static_cast<std::int64_t>(rows.size()));
  EXPECT_LE(types.size(), rows.size());
  // The planar 3-RRR (R||R||R legs, 2T1R) and its arrangement variants with
  // coaxial base or platform joints are one type; by default only the
  // planar 3-RRR itself is shown.
  const auto planar_rows = [](const nlohmann::json& rows) {
    std::vector<const nlohmann::json*> planar;
    for (const auto& row : rows) {
      if (row["poc"]["label"] == "2T1R" && row["legs"][0]["chain"] == "R||R||R") {
        planar.push_back(&row);
      }
    }
    return planar;
  };
  EXPECT_EQ(planar_rows(rows).size(), 1u);
  EXPECT_EQ(planar_rows(types).size(), 1u);
  const auto every_type = Query("--all --group-by type");
  const auto every_planar = planar_rows(every_type);
  ASSERT_EQ(every_planar.size(), 1u);
  EXPECT_EQ((*every_planar[0])["count"].get<std::size_t>(), planar_rows(*all_).size());
  EXPECT_GE(planar_rows(*all_).size(), 3u);
  EXPECT_LT(every_type.size(), all_->size());
  // A limit counts types.
  EXPECT_EQ(Query("--group-by type --limit 3").size(), 3u);
}

TEST_F(QueryFiltersTest, TwentyRandomRowsReanalysedByIdAndByNotation) {
  std::mt19937 random(20261213);
  std::uniform_int_distribution<std::size_t> pick(0, all_->size() - 1);
  for (int n = 0; n < 20; ++n) {
    const auto& row = (*all_)[pick(random)];
    const std::string notation = row["notation"];
    const auto by_id = RunPocsynth("analyze --json --db " + ShellQuote(Db()) + " --id " +
                                   std::to_string(row["id"].get<std::int64_t>()));
    ASSERT_EQ(by_id.status, 0) << notation << ": " << by_id.err;
    const auto by_notation =
        RunPocsynth("analyze --json --verify --mechanism " + ShellQuote(notation));
    ASSERT_EQ(by_notation.status, 0) << notation << ": " << by_notation.err;
    const auto id_json = nlohmann::json::parse(by_id.out);
    const auto text_json = nlohmann::json::parse(by_notation.out);
    EXPECT_EQ(id_json["catalogue"]["reproduced"], true) << notation;
    for (const auto* analysed : {&id_json, &text_json}) {
      EXPECT_EQ((*analysed)["dof"], row["dof"]) << notation;
      EXPECT_EQ((*analysed)["poc"]["label"], row["poc"]["label"]) << notation;
      EXPECT_EQ((*analysed)["overconstraints"], row["overconstraints"]) << notation;
      std::vector<int> loops;
      for (const auto& loop : (*analysed)["loops"]) loops.push_back(loop["xi"]);
      EXPECT_EQ(nlohmann::json(loops), row["loops"]) << notation;
      ASSERT_EQ((*analysed)["legs"].size(), row["legs"].size()) << notation;
      for (std::size_t l = 0; l < row["legs"].size(); ++l) {
        EXPECT_EQ((*analysed)["legs"][l]["matrix"], row["legs"][l]["matrix"]) << notation;
      }
      if (row.contains("numeric")) {
        EXPECT_EQ((*analysed)["numeric"]["dof"], row["numeric"]["dof"]) << notation;
        EXPECT_EQ((*analysed)["numeric"]["agrees"], row["numeric"]["agrees"]) << notation;
        EXPECT_EQ((*analysed)["numeric"]["verdict"], row["numeric"]["verdict"]) << notation;
      }
    }
    EXPECT_EQ(id_json["degenerate"], text_json["degenerate"]) << notation;
  }
}

TEST_F(QueryFiltersTest, QueryAndAnalyzeUseTheSameVerdictWords) {
  // Rows of each verdict the catalogue holds: the words of `query` are the
  // words `analyze --db --id` prints for the same row.
  std::map<std::string, int> checked;
  for (const auto& row : *all_) {
    if (!row.contains("numeric")) continue;
    const std::string verdict = row["numeric"]["verdict"];
    if (checked[verdict] >= 2) continue;
    const auto text = RunPocsynth("analyze --db " + ShellQuote(Db()) + " --id " +
                                  std::to_string(row["id"].get<std::int64_t>()));
    ASSERT_EQ(text.status, 0) << text.err;
    std::string words = verdict;
    words[0] = 'E';
    EXPECT_NE(text.out.find(words), std::string::npos) << row["notation"] << "\n" << text.out;
    EXPECT_EQ(text.out.find("DISAGREE") != std::string::npos, verdict == "engines DISAGREE")
        << text.out;
    ++checked[verdict];
  }
  EXPECT_EQ(checked["engines agree"], 2);
  EXPECT_EQ(checked["engines not compared"], 2);  // a finite mobility undecided
  // query's own text: every row of this catalogue is the motion of its
  // declared topology on both routes, and no row disagrees (the rows whose
  // local dimension test depended on the realisation moved with their
  // relations kept); the rows not compared say why, in analyze's words.
  const auto plain = RunPocsynth("query --all --db " + ShellQuote(Db()));
  ASSERT_EQ(plain.status, 0);
  EXPECT_EQ(plain.out.find("DISAGREE"), std::string::npos);
  EXPECT_NE(plain.out.find("engines not compared: a finite mobility is undecided"),
            std::string::npos);
}

// One listing: `report` takes query's filters and shows exactly its rows, in
// its order, for the same arguments (the page's header is that query).
TEST_F(QueryFiltersTest, NameListsTheRowsWithTheLegsOfALiteratureMechanism) {
  // The seed paper's 3-RRC (examples/3-rrc-translational-seed-paper.json):
  // its leg R||R||C in every arrangement, and no other row. Counted
  // independently from the notations of every stored row.
  std::set<std::int64_t> expected;
  for (const auto& row : *all_) {
    const std::string notation = row["notation"];
    if (notation == "3-R||R||C" || notation.rfind("3-R||R||C,", 0) == 0) {
      expected.insert(row["id"].get<std::int64_t>());
    }
  }
  ASSERT_GE(expected.size(), 5u);
  EXPECT_EQ(Ids(Query("--name 3-RRC --all")), expected);
  // The listed ones include the paper's own arrangement.
  const auto listed = Query("--name " + ShellQuote("3-RRC translational (seed paper)"));
  bool papers = false;
  for (const auto& row : listed) {
    papers |= row["notation"] == "3-R||R||C, base coplanar, platform coplanar";
  }
  EXPECT_TRUE(papers);
  // Legs that differ are in no catalogue of equal legs: said, exit 2.
  const auto tricept = RunPocsynth("query --db " + ShellQuote(Db()) + " --name Tricept");
  EXPECT_EQ(tricept.status, 2);
  EXPECT_NE(tricept.err.find("has legs that differ"), std::string::npos) << tricept.err;
}

TEST_F(QueryFiltersTest, RotationsFirstLabelsListTheSameRows) {
  // The literature writes 2R1T as often as 1T2R (issue 26).
  for (const auto& [ours, theirs] : {std::pair{"1T2R", "2R1T"}, std::pair{"3T1R", "1R3T"},
                                     std::pair{"2T1R", "1R2T"}}) {
    const auto rows = Ids(Query(std::string("--poc ") + ours + " --all"));
    EXPECT_FALSE(rows.empty()) << ours;
    EXPECT_EQ(Ids(Query(std::string("--poc ") + theirs + " --all")), rows) << theirs;
  }
}

TEST_F(QueryFiltersTest, ReportListsExactlyTheRowsOfQuery) {
  const std::string out = (*dir_ / "report.html").string();
  for (const std::string args :
       {"--poc 3T --legs 3 --limit 6", "--poc 2T1R --legs 3 --actuated base --limit 5",
        "--poc 3T1R --max-prismatic 2 --max-overconstraints 6 --limit 4",
        "--dof 1 --base parallel --limit 5", "--poc 1T --all --pure --limit 5"}) {
    SCOPED_TRACE(args);
    std::vector<std::int64_t> listed;
    for (const auto& row : Query(args)) listed.push_back(row["id"].get<std::int64_t>());
    ASSERT_FALSE(listed.empty());
    const auto report = RunPocsynth("report --db " + ShellQuote(Db()) + " " + args + " -o " +
                                    ShellQuote(out));
    ASSERT_EQ(report.status, 0) << report.err;
    std::ifstream in(out);
    const std::string html((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::vector<std::int64_t> shown;
    for (std::size_t at = html.find("#"); at != std::string::npos; at = html.find("#", at + 1)) {
      std::size_t end = at + 1;
      while (end < html.size() && std::isdigit(static_cast<unsigned char>(html[end]))) ++end;
      if (end > at + 1 && html.compare(end, 2, "  ") == 0) {
        shown.push_back(std::stoll(html.substr(at + 1, end - at - 1)));
      }
    }
    EXPECT_EQ(shown, listed);
    EXPECT_NE(html.find("pocsynth query --db"), std::string::npos);
  }
}

TEST_F(QueryFiltersTest, BadFilterValuesAreOneLineErrors) {
  for (const std::string args :
       {"--leg-type RXP", "--base round", "--group-by legs", "--max-joints -1",
        "--actuated top"}) {
    const auto result = RunPocsynth("query --db " + ShellQuote(Db()) + " " + args);
    EXPECT_EQ(result.status, 2) << args;
    EXPECT_TRUE(result.out.empty()) << args;
    EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
  }
  const auto missing = RunPocsynth("analyze --db " + ShellQuote(Db()) + " --id 99999999");
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("no mechanism with id 99999999"), std::string::npos) << missing.err;
}

}  // namespace
}  // namespace pocsynth
