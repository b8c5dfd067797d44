// Page assembly: marks filled in one pass, JSON that cannot end its <script>, the libraries
// inlined with their licences, and a clear error naming the Debian package when one is missing.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>

#include "common/input_error.hpp"
#include "isee/view/page.hpp"

using namespace isee::view;

TEST_CASE("fill_template: each mark once, in one pass, unknown or missing marks are errors", "[view]") {
  CHECK(fill_template("a<!--ISEE:X-->b<!--ISEE:Y-->c", {{"X", "1"}, {"Y", "<!--ISEE:X-->"}}) == "a1b<!--ISEE:X-->c");
  CHECK_THROWS_WITH(fill_template("a<!--ISEE:X-->", {}), Catch::Contains("ISEE:X"));
  CHECK_THROWS_WITH(fill_template("a", {{"X", "1"}}), Catch::Contains("no <!--ISEE:X--> mark"));
  CHECK_THROWS(fill_template("a<!--ISEE:X", {{"X", "1"}}));
}

TEST_CASE("script_json: no '<' survives, so neither </script nor <!-- can end or bend the element", "[view]") {
  const nlohmann::json j = {{"svg", "</script><!-- <script>"}, {"n", 1.5}};
  const auto text = script_json(j);
  CHECK(text.find('<') == std::string::npos);
  CHECK(nlohmann::json::parse(text) == j);
  CHECK(script_json(nlohmann::json("bad \xff utf-8")).find("bad") != std::string::npos);  // replaced, not thrown
}

TEST_CASE("html_escape: markup characters become entities", "[view]") {
  CHECK(html_escape("<a href=\"x\">&'</a>") == "&lt;a href=&quot;x&quot;&gt;&amp;&#39;&lt;/a&gt;");
}

TEST_CASE("library_scripts: three.js, OrbitControls and Chart.js inlined with licence notices", "[view]") {
  const auto libs = library_scripts();
  CHECK(libs.find("three.js r111, inlined from") != std::string::npos);
  CHECK(libs.find("OrbitControls") != std::string::npos);
  CHECK(libs.find("Chart.js 3, inlined from") != std::string::npos);
  CHECK(libs.find("Permission is hereby granted") != std::string::npos);  // the MIT (Expat) notice
  CHECK(libs.size() > 1'000'000);
}

TEST_CASE("library_scripts: a missing library is an error naming the file and the Debian package", "[view]") {
  const auto empty = std::filesystem::temp_directory_path() / "isee-no-javascript";
  std::filesystem::create_directories(empty);
  ::setenv("ISEE_JAVASCRIPT_DIR", empty.c_str(), 1);
  CHECK_THROWS_WITH(library_scripts(), Catch::Contains("three/three.min.js") && Catch::Contains("libjs-three"));
  ::unsetenv("ISEE_JAVASCRIPT_DIR");
}

TEST_CASE("replay_page: one self-contained document, nothing loaded from elsewhere", "[view]") {
  const nlohmann::json data = {{"title", "a <b> title"}, {"format", "isee.replay"}};
  const auto page = replay_page(data);
  CHECK(page.rfind("<!DOCTYPE html>", 0) == 0);
  CHECK(page.find("<title>a &lt;b&gt; title</title>") != std::string::npos);
  CHECK(page.find("id=\"isee-replay-data\"") != std::string::npos);
  CHECK(page.find("<!--ISEE:") == std::string::npos);
  // No element refers to another file or host.
  for (const char* attr : {" src=\"http", " href=\"http", " src=\"//", " href=\"//", "<link "})
    CHECK(page.find(attr) == std::string::npos);
  CHECK(asset("replay.js").find("IseeReplay") != std::string_view::npos);
  CHECK_THROWS(asset("nope.js"));
}
