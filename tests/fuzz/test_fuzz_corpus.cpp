// Corpus-driven fuzzing for compilers without libFuzzer (and for CI): every seed in corpus/, then
// thousands of seeded mutations of each (bit flips, byte insertions and deletions, splices of
// grammar tokens); a seed named regress_* (a large input that once crashed the engine) runs once as
// it is. Deterministic: the same seeds and mutations on every run. ctest's timeout is
// the hang detector.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "tests/fuzz/fuzz_targets.hpp"

namespace dronebee::fuzz {
namespace {

namespace fs = std::filesystem;

struct Seed {
  std::string bytes;
  bool mutate = true;  // regress_*: a large input that once crashed, run once as it is
};

std::vector<Seed> readCorpus(const std::string& kind) {
  std::vector<Seed> out;
  const fs::path dir = fs::path(DRONEBEE_SOURCE_DIR) / "tests/fuzz/corpus" / kind;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir)) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    std::ifstream in(f, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    out.push_back({ss.str(), f.filename().string().rfind("regress_", 0) != 0});
  }
  return out;
}

std::string mutate(std::string s, std::mt19937& rng, const std::vector<std::string>& tokens) {
  const int edits = 1 + static_cast<int>(rng() % 4);
  for (int e = 0; e < edits; ++e) {
    const std::size_t pos = s.empty() ? 0 : rng() % (s.size() + 1);
    switch (rng() % 5) {
      case 0:
        if (!s.empty() && pos < s.size()) s[pos] = static_cast<char>(s[pos] ^ (1u << (rng() % 8)));
        break;
      case 1:
        s.insert(pos, 1, static_cast<char>(rng() % 256));
        break;
      case 2:
        if (!s.empty() && pos < s.size()) s.erase(pos, 1 + rng() % std::min<std::size_t>(16, s.size() - pos));
        break;
      case 3:
        s.insert(pos, tokens[rng() % tokens.size()]);
        break;
      default: {  // duplicate a slice: deep nesting, repeated subtrees
        if (s.size() > 2) {
          const std::size_t a = rng() % s.size();
          const std::size_t len = 1 + rng() % std::min<std::size_t>(64, s.size() - a);
          s.insert(pos, s.substr(a, len));
        }
      }
    }
  }
  return s;
}

template <class Fn>
void fuzzCorpus(const std::string& kind, const std::vector<std::string>& tokens, int mutations, Fn target) {
  const auto corpus = readCorpus(kind);
  ASSERT_FALSE(corpus.empty()) << "no seeds in tests/fuzz/corpus/" << kind;
  std::mt19937 rng(20261212);
  std::size_t inputs = 0;
  for (const auto& [seed, mutable_seed] : corpus) {
    target(reinterpret_cast<const std::uint8_t*>(seed.data()), seed.size());
    std::string current = seed;
    for (int i = 0; mutable_seed && i < mutations; ++i) {
      current = (rng() % 4 == 0) ? seed : mutate(current, rng, tokens);
      target(reinterpret_cast<const std::uint8_t*>(current.data()), current.size());
      ++inputs;
    }
  }
  ::testing::Test::RecordProperty("inputs", static_cast<int>(inputs));
  EXPECT_GT(inputs, 0u);
}

TEST(FuzzCorpus, TreeXmlLoaderNeverCrashesOrHangs) {
  const std::vector<std::string> tokens = {
      "<Sequence>",
      "</Sequence>",
      "<SubTree ID=\"A\"/>",
      "<BehaviorTree ID=\"A\">",
      "</BehaviorTree>",
      "<Inverter>",
      "</Inverter>",
      "{key}",
      "{=}",
      "{@root}",
      "_skipIf=\"x\"",
      " n=\"",
      "\"",
      "<",
      ">",
      "/>",
      "<include path=\"x.xml\"/>",
      "_autoremap=\"true\"",
      "&amp;",
      "<!--",
      "-->",
      "<Act n=\"{k}\" out=\"{k}\"/>",
      "<Switch2 variable=\"a\" case_1=\"b\" case_2=\"c\">",
      "<TreeNodesModel><SubTree ID=\"A\"><input_port name=\"p\"/></SubTree></TreeNodesModel>"};
  fuzzCorpus("xml", tokens, 5000, &fuzzTreeXml);
}

TEST(FuzzCorpus, ScriptParserNeverCrashesOrHangs) {
  const std::vector<std::string> tokens = {":=", "=",  "+=",         "(", ")",  "?",   ":",  "&&",  "||",
                                           "!",  "..", "'",          "x", "@x", "RED", "0x", "1e9", ".5",
                                           ";",  "==", "((((((((((", "-", "~",  "/ 0", "s",  "b"};
  fuzzCorpus("script", tokens, 4000, &fuzzScript);
}

TEST(FuzzCorpus, ScriptEvaluationNeverCrashesOrHangs) {
  const std::vector<std::string> tokens = {"i",  "u",  "l",       "f",     "d",
                                           "b",  "s",  "st",      "x",     "+=",
                                           "-=", "*=", "/=",      ":=",    "BIG",
                                           "-1", "*",  " / -1",   "+",     "-",
                                           "~",  "..", "0.0/0.0", "1e308", "9223372036854775807",
                                           ";"};
  fuzzCorpus("script", tokens, 3000, &fuzzScriptEvaluation);
}

}  // namespace
}  // namespace dronebee::fuzz
