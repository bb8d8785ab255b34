// SPDX-License-Identifier: MIT
// main() of every property executable (instead of gtest_main).
//
// Without --shard, --seed or --cases it is GoogleTest's main: RC_PARAMS configures RapidCheck (the
// fast tier). With any of them it runs the nightly tier as a set of blocks:
//   --cases C (SAMS_PROPERTY_CASES, default 100000)  cases per property of the whole run
//   --seed S  (SAMS_PROPERTY_SEED, required)          the run's seed, the same on every shard
//   --blocks B (SAMS_PROPERTY_BLOCKS, default 64)     the run is cut into B blocks
//   --shard I/N (SAMS_SHARD, default 1/1)             this process runs blocks b with b mod N = I-1
//   --summary-dir DIR (SAMS_PROPERTY_SUMMARY_DIR, .)  where properties-<group>-shard-I-of-N.json goes
// Block b (0-based) is one RapidCheck run of every property with seed block_seed(S, b) and
// C*(b+1)/B - C*b/B cases. It depends on S, C, B and b only, never on N: the blocks of the N shards
// partition the blocks of the 1/1 run, case for case, and a failing block replays alone with
// RC_PARAMS="seed=<its seed> max_success=<its cases>". The tests that are not RapidCheck properties
// run once, in block 0. properties/merge_shards.py merges the shard files into the 1/1 summary.
// Each block runs in a forked child: RapidCheck reads RC_PARAMS once per process.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#ifndef SAMS_PROPERTY_GROUP
#define SAMS_PROPERTY_GROUP "unknown"
#endif
#ifndef SAMS_PROPERTY_NAMES  // "Suite.name:Suite.name", the RC_GTEST_PROPs of the group (CMake)
#define SAMS_PROPERTY_NAMES ""
#endif

namespace {

struct RunPlan {
  std::uint64_t seed = 0;
  long long cases = 100000;
  long long blocks = 64;
  int shard = 1;
  int shards = 1;
  std::string summary_dir = ".";
};

/// SplitMix64's finaliser: neighbouring block indices give unrelated seeds.
std::uint64_t mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

std::uint64_t block_seed(std::uint64_t seed, long long block) {
  return mix(seed + 0x9E3779B97F4A7C15ULL * static_cast<std::uint64_t>(block + 1));
}

long long block_cases(const RunPlan& p, long long b) {
  return p.cases * (b + 1) / p.blocks - p.cases * b / p.blocks;
}

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (const unsigned char ch : s) {
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += static_cast<char>(ch);
    } else if (ch == '\n') {
      out += "\\n";
    } else if (ch < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", ch);
      out += buf;
    } else {
      out += static_cast<char>(ch);
    }
  }
  return out + "\"";
}

std::set<std::string> split_names(const std::string& s) {
  std::set<std::string> names;
  std::stringstream in(s);
  for (std::string name; std::getline(in, name, ':');) {
    if (!name.empty())
      names.insert(name);
  }
  return names;
}

/// The value of --name V or --name=V at argv[i] (advancing i), else nullptr.
const char* flag_value(int argc, char** argv, int& i, const char* name) {
  const std::size_t n = std::strlen(name);
  if (std::strncmp(argv[i], name, n) != 0)
    return nullptr;
  if (argv[i][n] == '=')
    return argv[i] + n + 1;
  if (argv[i][n] == '\0' && i + 1 < argc)
    return argv[++i];
  return nullptr;
}

[[noreturn]] void usage_error(const std::string& what) {
  std::cerr << "properties_" SAMS_PROPERTY_GROUP ": " << what << "\n";
  std::exit(2);
}

bool parse_shard(const std::string& text, RunPlan& p) {
  int i = 0;
  int n = 0;
  char extra = 0;
  if (std::sscanf(text.c_str(), "%d/%d%c", &i, &n, &extra) != 2 || i < 1 || i > n)
    return false;
  p.shard = i;
  p.shards = n;
  return true;
}

/// One test's outcome in one block, written by the child, read by the parent.
struct Outcome {
  std::string name;
  bool passed = true;
  long long cases = 0;
  std::string message;
};

/// Child side: records each test's verdict and, for a failing property, RapidCheck's case count.
class BlockRecorder : public testing::EmptyTestEventListener {
 public:
  BlockRecorder(std::string path, long long cases) : path_(std::move(path)), cases_(cases) {}
  void OnTestStart(const testing::TestInfo&) override { message_.clear(); }
  void OnTestPartResult(const testing::TestPartResult& r) override {
    if (r.failed())
      message_ += r.message();
  }
  void OnTestEnd(const testing::TestInfo& info) override {
    std::ofstream out(path_, std::ios::app);
    long long cases = cases_;
    for (const char* key : {"Falsifiable after ", "Gave up after "}) {
      const auto at = message_.find(key);
      if (at != std::string::npos)
        cases = std::atoll(message_.c_str() + at + std::strlen(key));
    }
    std::string msg = message_.substr(0, 600);
    for (char& ch : msg) {
      if (ch == '\n' || ch == '\t')
        ch = ' ';
    }
    out << info.test_suite_name() << '.' << info.name() << '\t' << (info.result()->Passed() ? 1 : 0) << '\t'
        << cases << '\t' << msg << '\n';
  }

 private:
  std::string path_;
  long long cases_;
  std::string message_;
};

std::string rc_params_for(std::uint64_t seed, long long cases) {
  // Other RapidCheck settings of RC_PARAMS (max_size, verbose_*) stay; seed and count are the block's.
  std::string kept;
  if (const char* env = std::getenv("RC_PARAMS")) {
    std::stringstream in(env);
    for (std::string tok; in >> tok;) {
      if (tok.rfind("seed=", 0) == 0 || tok.rfind("max_success=", 0) == 0 || tok.rfind("reproduce=", 0) == 0)
        continue;
      kept += tok + " ";
    }
  }
  return kept + "seed=" + std::to_string(seed) + " max_success=" + std::to_string(cases);
}

struct BlockResult {
  std::vector<Outcome> outcomes;
  std::string reproduce;  // RapidCheck's RC_PARAMS="reproduce=..." line, when a property failed
  std::string error;      // the child died or wrote nothing
};

BlockResult run_block(const RunPlan& p, long long b, const std::string& base_filter,
                      const std::set<std::string>& plain) {
  const std::string tag = std::filesystem::path(p.summary_dir) /
                          (".properties-" SAMS_PROPERTY_GROUP "-block-" + std::to_string(b));
  const std::string record = tag + ".tsv";
  const std::string log = tag + ".log";
  std::filesystem::remove(record);
  std::string filter = base_filter.empty() ? "*" : base_filter;
  if (b != 0 && !plain.empty()) {  // the tests that are not properties run in block 0 only
    std::string negative;
    for (const auto& name : plain) negative += (negative.empty() ? "" : ":") + name;
    filter += (filter.find('-') == std::string::npos ? "-" : ":") + negative;
  }
  std::cout.flush();
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    std::FILE* f = std::freopen(log.c_str(), "w", stdout);
    if (f == nullptr || dup2(fileno(stdout), 2) < 0)
      std::_Exit(3);
    setenv("RC_PARAMS", rc_params_for(block_seed(p.seed, b), block_cases(p, b)).c_str(), 1);
    GTEST_FLAG_SET(filter, filter);
    testing::UnitTest::GetInstance()->listeners().Append(new BlockRecorder(record, block_cases(p, b)));
    const int rc = RUN_ALL_TESTS();
    std::fflush(nullptr);
    std::exit(rc);  // static destructors run: RapidCheck prints its reproduce line there
  }
  BlockResult result;
  int status = 0;
  if (pid < 0 || waitpid(pid, &status, 0) < 0) {
    result.error = "fork failed";
    return result;
  }
  std::ifstream logf(log);
  for (std::string line; std::getline(logf, line);) {
    std::cout << line << '\n';  // the block's output, in the shard's log
    if (line.find("RC_PARAMS=\"reproduce=") != std::string::npos)
      result.reproduce = line;
  }
  std::ifstream rec(record);
  for (std::string line; std::getline(rec, line);) {
    std::stringstream in(line);
    Outcome o;
    std::string passed;
    std::string cases;
    std::getline(in, o.name, '\t');
    std::getline(in, passed, '\t');
    std::getline(in, cases, '\t');
    std::getline(in, o.message);
    o.passed = passed == "1";
    o.cases = std::atoll(cases.c_str());
    result.outcomes.push_back(o);
  }
  if (!WIFEXITED(status) || (WEXITSTATUS(status) != 0 && WEXITSTATUS(status) != 1) ||
      result.outcomes.empty()) {
    result.error = WIFSIGNALED(status) ? "killed by signal " + std::to_string(WTERMSIG(status))
                                       : "exit " + std::to_string(WEXITSTATUS(status)) +
                                             (result.outcomes.empty() ? ", no test ran" : "");
  }
  std::filesystem::remove(record);
  std::filesystem::remove(log);
  return result;
}

struct PropertyTotal {
  long long cases = 0;
  long long failures = 0;
  std::string failed_json;  // the failing blocks, as JSON objects
};

int run_shard(const RunPlan& p, char* exe) {
  const auto t0 = std::chrono::steady_clock::now();
  std::filesystem::create_directories(p.summary_dir);
  const std::set<std::string> props = split_names(SAMS_PROPERTY_NAMES);
  std::set<std::string> plain;
  const auto* unit = testing::UnitTest::GetInstance();
  for (int i = 0; i < unit->total_test_suite_count(); ++i) {
    const auto* suite = unit->GetTestSuite(i);
    for (int j = 0; j < suite->total_test_count(); ++j) {
      const std::string name = std::string(suite->name()) + "." + suite->GetTestInfo(j)->name();
      if (!props.count(name))
        plain.insert(name);
    }
  }
  const std::string base_filter = GTEST_FLAG_GET(filter) == "*" ? "" : GTEST_FLAG_GET(filter);
  const std::string shard = std::to_string(p.shard) + "/" + std::to_string(p.shards);
  const std::string self = std::string("properties_") + SAMS_PROPERTY_GROUP;
  const std::string shard_replay = std::string(exe) + " --shard " + shard + " --seed " +
                                   std::to_string(p.seed) + " --cases " + std::to_string(p.cases) +
                                   " --blocks " + std::to_string(p.blocks) +
                                   (base_filter.empty() ? "" : " --gtest_filter='" + base_filter + "'");
  std::cout << self << ": shard " << shard << " of a run of " << p.cases << " cases per property in "
            << p.blocks << " blocks, seed " << p.seed << "\n";
  std::map<std::string, PropertyTotal> totals;
  std::map<std::string, std::string> tests;  // plain tests: name -> verdict object
  std::string seeds;
  std::string errors;
  long long cases = 0;
  long long failures = 0;
  for (long long b = p.shard - 1; b < p.blocks; b += p.shards) {
    const std::uint64_t s = block_seed(p.seed, b);
    const long long n = block_cases(p, b);
    std::cout << self << ": block " << b << " (seed " << s << ", " << n << " cases)" << std::endl;
    const BlockResult r = run_block(p, b, base_filter, plain);
    seeds += std::string(seeds.empty() ? "" : ", ") + "{\"block\": " + std::to_string(b) +
             ", \"seed\": " + std::to_string(s) + ", \"cases\": " + std::to_string(n) + "}";
    if (!r.error.empty()) {
      ++failures;
      errors += std::string(errors.empty() ? "" : ", ") + "{\"block\": " + std::to_string(b) +
                ", \"error\": " + json_string(r.error) + "}";
      std::cout << self << ": block " << b << " did not finish (" << r.error
                << "); replay it alone: RC_PARAMS=\"seed=" << s << " max_success=" << n << "\" " << exe
                << "\n";
    }
    for (const Outcome& o : r.outcomes) {
      if (!props.count(o.name)) {
        tests[o.name] = std::string("{\"verdict\": \"") + (o.passed ? "pass" : "fail") +
                        "\", \"message\": " + json_string(o.message) + "}";
        failures += o.passed ? 0 : 1;
        continue;
      }
      PropertyTotal& t = totals[o.name];
      t.cases += o.cases;
      cases += o.cases;
      if (o.passed)
        continue;
      ++t.failures;
      ++failures;
      const std::string replay = "RC_PARAMS=\"seed=" + std::to_string(s) +
                                 " max_success=" + std::to_string(n) + "\" " + exe +
                                 " --gtest_filter=" + o.name;
      t.failed_json += std::string(t.failed_json.empty() ? "" : ", ") + "{\"block\": " + std::to_string(b) +
                       ", \"seed\": " + std::to_string(s) + ", \"cases\": " + std::to_string(o.cases) +
                       ", \"message\": " + json_string(o.message) +
                       ", \"reproduce\": " + json_string(r.reproduce) +
                       ", \"replay\": " + json_string(replay) + "}";
      std::cout << self << ": FAILED " << o.name << " in block " << b << " of shard " << shard << " after "
                << o.cases << " cases.\n  replay the block alone: " << replay
                << "\n  replay the shard: " << shard_replay << "\n";
    }
  }
  const std::string file = std::filesystem::path(p.summary_dir) /
                           ("properties-" SAMS_PROPERTY_GROUP "-shard-" + std::to_string(p.shard) + "-of-" +
                            std::to_string(p.shards) + ".json");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::ofstream out(file);
  out << "{\n  \"format\": \"sams-property-shard/1\",\n  \"group\": \"" SAMS_PROPERTY_GROUP "\",\n"
      << "  \"base_seed\": " << p.seed << ",\n  \"total_cases\": " << p.cases
      << ",\n  \"blocks\": " << p.blocks << ",\n  \"filter\": " << json_string(base_filter)
      << ",\n  \"shard\": \"" << shard << "\",\n  \"shard_count\": " << p.shards
      << ",\n  \"cases\": " << cases << ",\n  \"failures\": " << failures << ",\n  \"seeds\": [" << seeds
      << "],\n  \"errors\": [" << errors << "],\n  \"properties\": {";
  bool first = true;
  for (const auto& [name, t] : totals) {
    out << (first ? "\n" : ",\n") << "    " << json_string(name) << ": {\"cases\": " << t.cases
        << ", \"failures\": " << t.failures << ", \"failed\": [" << t.failed_json << "]}";
    first = false;
  }
  out << "\n  },\n  \"tests\": {";
  first = true;
  for (const auto& [name, v] : tests) {
    out << (first ? "\n" : ",\n") << "    " << json_string(name) << ": " << v;
    first = false;
  }
  out << "\n  },\n  \"seconds\": " << seconds << "\n}\n";
  std::cout << self << ": shard " << shard << ": " << cases << " cases, " << failures
            << " failure(s), summary " << file << "\n";
  return failures == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);  // removes the --gtest_* flags
  RunPlan plan;
  bool sharded = false;
  bool have_seed = false;
  std::string shard_text = std::getenv("SAMS_SHARD") ? std::getenv("SAMS_SHARD") : "";
  if (const char* e = std::getenv("SAMS_PROPERTY_CASES"))
    plan.cases = std::atoll(e);
  if (const char* e = std::getenv("SAMS_PROPERTY_BLOCKS"))
    plan.blocks = std::atoll(e);
  if (const char* e = std::getenv("SAMS_PROPERTY_SUMMARY_DIR"))
    plan.summary_dir = e;
  if (const char* e = std::getenv("SAMS_PROPERTY_SEED")) {
    plan.seed = std::strtoull(e, nullptr, 10);
    have_seed = true;
  }
  for (int i = 1; i < argc; ++i) {
    if (const char* v = flag_value(argc, argv, i, "--shard")) {
      shard_text = v;  // the flag wins over SAMS_SHARD
    } else if (const char* v = flag_value(argc, argv, i, "--cases")) {
      plan.cases = std::atoll(v);
    } else if (const char* v = flag_value(argc, argv, i, "--seed")) {
      plan.seed = std::strtoull(v, nullptr, 10);
      have_seed = true;
    } else if (const char* v = flag_value(argc, argv, i, "--blocks")) {
      plan.blocks = std::atoll(v);
    } else if (const char* v = flag_value(argc, argv, i, "--summary-dir")) {
      plan.summary_dir = v;
    } else {
      usage_error(std::string("unknown argument ") + argv[i] +
                  " (--shard I/N, --seed S, --cases C, --blocks B, --summary-dir DIR, or --gtest_* flags)");
    }
    sharded = true;
  }
  // SAMS_SHARD alone does not switch the fast tier (RC_PARAMS, no flags) into blocks.
  if (!sharded)
    return RUN_ALL_TESTS();
  if (!shard_text.empty() && !parse_shard(shard_text, plan))
    usage_error("shard '" + shard_text + "': expected I/N, e.g. 2/4");
  if (!have_seed)
    usage_error("a sharded run needs --seed S (or SAMS_PROPERTY_SEED): every shard must use the same");
  if (plan.cases < 1)
    usage_error("--cases must be at least 1");
  if (plan.blocks < 1)
    usage_error("--blocks must be at least 1");
  if (plan.blocks > plan.cases)
    plan.blocks = plan.cases;  // no empty block
  return run_shard(plan, argv[0]);
}
