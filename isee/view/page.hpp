#pragma once
// Self-contained HTML pages (isee replay, isee report, isee dashboard): a template from
// isee/view/assets with the libraries inlined from their Debian packages at generation time
// (three.js, its OrbitControls, Chart.js, each with its licence notice), so a page works offline
// from file:// and can be mailed. Nothing is loaded from the network.
#include <initializer_list>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace isee::view {

// An asset compiled into the binary from isee/view/assets (e.g. "replay.js"); throws
// std::out_of_range for an unknown name.
std::string_view asset(std::string_view name);

// The libraries as <script> elements, read from ISEE_JAVASCRIPT_DIR (default /usr/share/javascript).
// Throws isee::InputError naming the missing file and the Debian package that ships it.
std::string library_scripts();

// `json` as the text of a <script type="application/json"> element ("</" cannot close it).
std::string script_json(const nlohmann::json& json);

// Replaces each "<!--ISEE:KEY-->" of `page` by parts[KEY]; throws std::logic_error if a key of
// `parts` is not in the template or the template keeps an unfilled placeholder.
std::string fill_template(std::string page, const std::map<std::string, std::string>& parts);

// Text for HTML element content or attribute values.
std::string html_escape(std::string_view text);

// The named assets (scripts) as one <script> element each.
std::string app_script(const std::vector<std::string_view>& names);

// One page of the template assets/page.html: every page (replay, report, dashboard) has the same
// head (error capture first, styles, inlined libraries) and differs in its body and scripts.
struct PageParts {
  std::string title;                      // plain text
  std::string generator;                  // e.g. "isee replay"
  std::string body_class;                 // e.g. "isee-page"
  std::string body;                       // HTML
  std::vector<std::string_view> styles;   // asset names, e.g. {"viewer.css"}
  std::vector<std::string_view> scripts;  // asset names, run after the data, in order
  std::string data;                       // <script type="application/json"> elements (script_json)
};
std::string page(const PageParts& parts);

// A <script type="application/json" id="ID"> element holding `json`.
std::string json_element(const std::string& id, const nlohmann::json& json);

// The standalone replay page of replay_data().
std::string replay_page(const nlohmann::json& replay);

}  // namespace isee::view
