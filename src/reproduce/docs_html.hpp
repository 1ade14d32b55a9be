// The project's docs/ rendered to HTML inside a report folder, so that the report's "why" links
// open a page a browser shows (headings with GitHub's anchors, links between the pages kept).
#pragma once

#include <filesystem>
#include <string>

namespace bioaware::reproduce {

/// GitHub's anchor of a Markdown heading's text: lower case, punctuation and symbols dropped
/// (letters of any script and digits kept), spaces as hyphens ("The thesis regime" ->
/// "the-thesis-regime", "C.F. of θ — why" -> "cf-of-θ--why").
std::string headingAnchor(const std::string& text);

/// The HTML of one Markdown page (GitHub's dialect: tables, autolinks, strikethrough), its
/// headings given their anchors (a repeated one gets -1, -2, ... as on GitHub) and its links
/// to other pages `X.md` turned into `X.html`. `title` is the page's <title>.
std::string markdownPage(const std::string& markdown, const std::string& title);

/// Renders every `*.md` of `docs_dir` to `out_dir/*.html` and copies the other files (images,
/// tables) beside them, folders kept. Returns the number of pages written. Throws
/// InputError("out_dir", ...) when a file cannot be written.
int renderDocs(const std::filesystem::path& docs_dir, const std::filesystem::path& out_dir);

}  // namespace bioaware::reproduce
