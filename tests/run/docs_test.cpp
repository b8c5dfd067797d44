// docs/experiments.md stays true to the parser: its all-keys example loads, and every key the
// parser accepts (read from its own "allowed: ..." messages, at every level) is documented.
#include <catch2/catch.hpp>

#include "common/app.hpp"
#include "tests/run/run_fixture.hpp"

namespace {

std::filesystem::path docs_dir() { return std::filesystem::path(ISEE_SOURCE_DIR) / "docs"; }

std::string between(const std::string& text, const std::string& begin, const std::string& end) {
  const auto a = text.find(begin);
  const auto b = text.find(end, a == std::string::npos ? 0 : a);
  if (a == std::string::npos || b == std::string::npos) return {};
  return text.substr(a + begin.size(), b - a - begin.size());
}

// The keys the parser allows where `text` puts the unknown key "zzz".
std::vector<std::string> allowed_keys(const std::string& text) {
  std::string message;
  try {
    evosun::parse_experiment(text, "probe.yaml", std::string(ISEE_TESTDATA_DIR));
  } catch (const isee::InputError& e) {
    message = e.what();
  }
  INFO(text << "\n-> " << message);
  REQUIRE(message.find("zzz") != std::string::npos);
  const auto list = between(message, "(allowed: ", ")");
  REQUIRE_FALSE(list.empty());
  std::vector<std::string> keys;
  std::size_t from = 0;
  while (from <= list.size()) {
    const auto comma = list.find(", ", from);
    keys.push_back(list.substr(from, comma == std::string::npos ? std::string::npos : comma - from));
    if (comma == std::string::npos) break;
    from = comma + 2;
  }
  return keys;
}

}  // namespace

TEST_CASE("docs/experiments.md: the all-keys example loads", "[run][config][docs]") {
  const auto doc = runtest::read_file(docs_dir() / "experiments.md");
  const auto yaml =
      between(doc, "<!-- experiment-all-keys:begin -->\n```yaml\n", "```\n<!-- experiment-all-keys:end -->");
  REQUIRE_FALSE(yaml.empty());
  const auto e = evosun::parse_experiment(yaml, "docs/experiments.md", docs_dir());
  CHECK(e.robot == "point");
  CHECK(e.evaluation.combine == hinton::Combine::Sum);
  CHECK(e.evolution.populations.size() == 2);
  CHECK(e.evaluation.sim.substeps == 2u);
}

TEST_CASE("docs/experiments.md documents every key the parser accepts", "[run][config][docs]") {
  const auto doc = runtest::read_file(docs_dir() / "experiments.md");
  const std::string pop = "populations:\n  - {name: a, empty: {outputs: [v.cmd]}}\n";
  const std::vector<std::pair<std::string, std::string>> levels{
      {"", pop + "zzz: 1\n"},
      {"budget", pop + "budget: {zzz: 1}\n"},
      {"evaluation", pop + "evaluation: {zzz: 1}\n"},
      {"evaluation.fitness[]", pop + "evaluation: {fitness: [{zzz: 1}]}\n"},
      {"evaluation.environment", pop + "evaluation: {environment: {zzz: 1}}\n"},
      {"evaluation.randomization", pop + "evaluation: {randomization: {zzz: 1}}\n"},
      {"populations[]", "populations:\n  - {name: a, empty: {outputs: [v.cmd]}, zzz: 1}\n"},
      {"populations[].empty", "populations:\n  - {name: a, empty: {outputs: [v.cmd], zzz: 1}}\n"},
      {"populations[].params", "populations:\n  - {name: a, empty: {outputs: [v.cmd]}, params: {zzz: 1}}\n"},
      {"blueprint[]", pop + "blueprint: [{zzz: 1}]\n"},
  };
  std::size_t checked = 0;
  for (const auto& [level, text] : levels) {
    for (const auto& key : allowed_keys(text)) {
      INFO("level '" << level << "' key '" << key << "'");
      const bool documented =
          doc.find("`" + key + "`") != std::string::npos || doc.find("." + key + "`") != std::string::npos;
      CHECK(documented);
      ++checked;
    }
  }
  CHECK(checked > 60);
}
