#include "isee/view/page.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "common/input_error.hpp"
#include "isee/view/embedded_assets.hpp"

namespace isee::view {
namespace {

struct Library {
  const char* name;
  const char* file;       // under the JavaScript directory
  const char* package;    // the Debian package that ships it
  const char* copyright;  // its Debian copyright file (licence notice)
};

constexpr Library kLibraries[] = {
    {"three.js r111", "three/three.min.js", "libjs-three", "/usr/share/doc/libjs-three/copyright"},
    {"three.js OrbitControls", "three/examples/js/controls/OrbitControls.js", "libjs-three",
     "/usr/share/doc/libjs-three/copyright"},
    {"Chart.js 3", "chart.js/chart.min.js", "libjs-chart.js", "/usr/share/doc/libjs-chart.js/copyright"},
};

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) return {};
  return text.str();
}

// Inside <script>, "</script" would end the element; inside /* */ a "*/" would end the comment.
std::string script_safe(std::string text) {
  for (std::size_t at = 0; (at = text.find("</", at)) != std::string::npos; at += 3) text.replace(at, 2, "<\\/");
  return text;
}

std::string comment_safe(std::string text) {
  for (std::size_t at = 0; (at = text.find("*/", at)) != std::string::npos;) text.replace(at, 2, "* /");
  return text;
}

}  // namespace

std::string_view asset(std::string_view name) {
  for (const auto& a : embedded_assets())
    if (a.name == name) return a.text;
  throw std::out_of_range("no embedded asset '" + std::string(name) + "'");
}

std::string library_scripts() {
  const char* env = std::getenv("ISEE_JAVASCRIPT_DIR");
  const std::filesystem::path dir = env && *env ? env : "/usr/share/javascript";
  std::string out;
  for (const auto& lib : kLibraries) {
    const auto path = dir / lib.file;
    std::string code = read_file(path);
    if (code.empty())
      throw InputError("cannot read " + path.string() + " (" + lib.name + "): install the Debian package " +
                       lib.package + " (scripts/install-deps does)");
    std::string notice = read_file(lib.copyright);
    if (notice.empty()) notice = std::string("MIT (Expat) licence; see the Debian package ") + lib.package + "\n";
    if (code.find("</script") != std::string::npos)
      throw InputError(path.string() + " contains \"</script\" and cannot be inlined");
    out += "<script>/* " + std::string(lib.name) + ", inlined from " + path.string() + " (Debian package " +
           lib.package + ").\n" + comment_safe(notice) + "*/\n" + code + "\n</script>\n";
  }
  return out;
}

std::string script_json(const nlohmann::json& json) {
  // '<' occurs only inside JSON strings, where \u003c means the same; so neither "</script" nor
  // "<!--" (which changes how HTML parses script text) can appear.
  std::string text = json.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    if (c == '<')
      out += "\\u003c";
    else
      out += c;
  }
  return out;
}

std::string fill_template(std::string page, const std::map<std::string, std::string>& parts) {
  // One pass over the template's own marks, so that filled-in text (data, titles) is never
  // searched for marks.
  static constexpr std::string_view kOpen = "<!--ISEE:", kClose = "-->";
  std::string out;
  std::set<std::string> used;
  std::size_t from = 0;
  for (std::size_t at; (at = page.find(kOpen, from)) != std::string::npos;) {
    const auto end = page.find(kClose, at + kOpen.size());
    if (end == std::string::npos) throw std::logic_error("page template has an unclosed <!--ISEE: mark");
    const std::string key = page.substr(at + kOpen.size(), end - at - kOpen.size());
    const auto part = parts.find(key);
    if (part == parts.end()) throw std::logic_error("page template mark <!--ISEE:" + key + "--> has no content");
    out.append(page, from, at - from).append(part->second);
    used.insert(key);
    from = end + kClose.size();
  }
  out.append(page, from, std::string::npos);
  for (const auto& [key, value] : parts)
    if (!used.count(key)) throw std::logic_error("page template has no <!--ISEE:" + key + "--> mark");
  return out;
}

std::string html_escape(std::string_view text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string app_script(const std::vector<std::string_view>& names) {
  std::string out;
  for (auto name : names) out += "<script>\n" + script_safe(std::string(asset(name))) + "</script>\n";
  return out;
}

std::string page(const PageParts& p) {
  std::string css;
  for (auto name : p.styles) css += asset(name);
  return fill_template(std::string(asset("page.html")),
                       {{"TITLE", html_escape(p.title)},
                        {"GENERATOR", html_escape(p.generator)},
                        {"BODY_CLASS", html_escape(p.body_class)},
                        {"CSS", "<style>\n" + css + "</style>"},
                        {"ERRORS", "<script>\n" + std::string(asset("errors.js")) + "</script>"},
                        {"LIBS", library_scripts()},
                        {"BODY", p.body},
                        {"DATA", p.data},
                        {"APP", app_script(p.scripts)}});
}

std::string json_element(const std::string& id, const nlohmann::json& json) {
  return "<script type=\"application/json\" id=\"" + id + "\">" + script_json(json) + "</script>\n";
}

std::string replay_page(const nlohmann::json& replay) {
  return page({replay.value("title", "isee replay"),
               "isee replay",
               "isee-page",
               "<div id=\"replay\" data-isee-replay=\"isee-replay-data\"></div>",
               {"viewer.css"},
               {"replay.js"},
               json_element("isee-replay-data", replay)});
}

}  // namespace isee::view
