// docs/ rendered into the report (src/reproduce/docs_html.hpp): GitHub's anchors, its tables, links
// between the pages, and every explanation a figure gives found on its rendered page.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "../../src/reproduce/docs_html.hpp"

namespace fs = std::filesystem;
using bioaware::reproduce::headingAnchor;
using bioaware::reproduce::markdownPage;

TEST(DocsHtml, AnchorsAreGithubs) {
  EXPECT_EQ(headingAnchor("The thesis regime"), "the-thesis-regime");
  EXPECT_EQ(headingAnchor("Why fig. 6.21b is not reproduced"), "why-fig-621b-is-not-reproduced");
  EXPECT_EQ(headingAnchor("What the thesis PI reproduces, and what it does not"),
            "what-the-thesis-pi-reproduces-and-what-it-does-not");
  // Punctuation and symbols go, letters of other scripts and digits stay, case folds.
  EXPECT_EQ(headingAnchor("Part 2 — the 1 kHz loop, p99.9 < 1 ms"), "part-2--the-1-khz-loop-p999--1-ms");
  EXPECT_EQ(headingAnchor("C.F. of θ → λ scales × 10⁶"), "cf-of-θ--λ-scales--10⁶");
  EXPECT_EQ(headingAnchor("Σ and `code_name`"), "σ-and-code_name");
}

TEST(DocsHtml, PagesHaveTablesAnchorsAndHtmlLinks) {
  const std::string page = markdownPage(
      "# Title\n\nSee [grasp](grasp.md#the-softhand), [here](#a-b), [web](https://x.org/a.md).\n\n"
      "## A b\n\n| k | v |\n|---|---|\n| 1 | 2 |\n\n## A b\n\ntext\n",
      "t");
  EXPECT_NE(page.find("<h1 id=\"title\">Title</h1>"), std::string::npos) << page;
  EXPECT_NE(page.find("<h2 id=\"a-b\">A b</h2>"), std::string::npos) << page;
  EXPECT_NE(page.find("<h2 id=\"a-b-1\">A b</h2>"), std::string::npos) << page;  // repeated: numbered
  EXPECT_NE(page.find("<table>"), std::string::npos) << page;
  EXPECT_NE(page.find("href=\"grasp.html#the-softhand\""), std::string::npos) << page;
  EXPECT_NE(page.find("href=\"#a-b\""), std::string::npos) << page;
  EXPECT_NE(page.find("href=\"https://x.org/a.md\""), std::string::npos) << page;  // not ours: kept
  EXPECT_EQ(page.find("| 1 |"), std::string::npos) << "a table left as text";
}

TEST(DocsHtml, EveryExplanationOfTheSectionsIsARenderedHeading) {
  // The explanations the sections cite ("docs/FILE.md#anchor" in src/reproduce/*.cpp).
  const fs::path source(BIOAWARE_SOURCE_DIR);
  const std::regex cited("\"docs/([a-z_-]+)\\.md#([^\"]+)\"");
  std::set<std::pair<std::string, std::string>> explanations;
  for (const auto& entry : fs::directory_iterator(source / "src/reproduce")) {
    std::ifstream in(entry.path());
    std::stringstream text;
    text << in.rdbuf();
    const std::string s = text.str();
    for (auto it = std::sregex_iterator(s.begin(), s.end(), cited); it != std::sregex_iterator(); ++it) {
      explanations.insert({(*it)[1].str(), (*it)[2].str()});
    }
  }
  ASSERT_FALSE(explanations.empty());
  for (const auto& [file, anchor] : explanations) {
    std::ifstream in(source / "docs" / (file + ".md"));
    ASSERT_TRUE(in) << file;
    std::stringstream text;
    text << in.rdbuf();
    const std::string page = markdownPage(text.str(), file);
    EXPECT_NE(page.find("id=\"" + anchor + "\""), std::string::npos) << "docs/" << file << ".md#" << anchor;
  }
}
