// docs/ as HTML pages in the report folder (docs_html.hpp), through cmark-gfm, GitHub's own
// Markdown library (BSD-2), so that a page reads as it does on GitHub.
#include "docs_html.hpp"

#include <cmark-gfm-core-extensions.h>
#include <cmark-gfm.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <memory>
#include <regex>
#include <sstream>

#include "bioaware/core/error.hpp"
#include "bioaware/core/markup.hpp"

namespace bioaware::reproduce {
namespace fs = std::filesystem;
namespace {

/// The code point of the UTF-8 sequence at text[i] (advancing i), or U+FFFD when malformed.
char32_t nextCodePoint(const std::string& text, std::size_t& i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char c = byte(i);
  int extra = c < 0x80 ? 0 : (c >> 5) == 0x6 ? 1 : (c >> 4) == 0xE ? 2 : (c >> 3) == 0x1E ? 3 : -1;
  if (extra < 0 || i + extra >= text.size() + (extra == 0 ? 1 : 0)) {
    ++i;
    return 0xFFFD;
  }
  char32_t cp = extra == 0 ? c : c & (0x3F >> extra);
  for (int k = 1; k <= extra; ++k) cp = (cp << 6) | (byte(i + k) & 0x3F);
  i += extra + 1;
  return cp;
}

/// Whether GitHub keeps a non-ASCII code point in an anchor: letters and digits (Latin, Greek,
/// Cyrillic, superscript digits), not punctuation, arrows or mathematical symbols.
bool keptInAnchor(char32_t cp) {
  if (cp == 0xB2 || cp == 0xB3 || cp == 0xB9 || cp == 0xB5 || cp == 0xAA || cp == 0xBA) return true;
  if (cp >= 0xC0 && cp <= 0x24F) return cp != 0xD7 && cp != 0xF7;
  if (cp >= 0x370 && cp <= 0x4FF) return cp != 0x37E && cp != 0x387;  // Greek, Cyrillic
  if (cp >= 0x2070 && cp <= 0x209F) return cp == 0x2070 || cp == 0x2071 || (cp >= 0x2074 && cp <= 0x2079) ||
                                           (cp >= 0x207F && cp <= 0x2089) || cp >= 0x2090;
  return false;
}

void appendUtf8(std::string& out, char32_t cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

/// The text of an HTML fragment: tags dropped, the entities cmark writes decoded.
std::string textOf(const std::string& html) {
  static const std::regex tag("<[^>]*>");
  std::string text = std::regex_replace(html, tag, "");
  static const std::pair<const char*, const char*> entities[] = {
      {"&amp;", "&"}, {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&#39;", "'"}};
  for (const auto& [from, to] : entities) {
    for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + 1)) {
      text.replace(at, std::char_traits<char>::length(from), to);
    }
  }
  return text;
}

struct CmarkDeleter {
  void operator()(cmark_parser* p) const { cmark_parser_free(p); }
  void operator()(cmark_node* n) const { cmark_node_free(n); }
};

std::string renderMarkdown(const std::string& markdown) {
  cmark_gfm_core_extensions_ensure_registered();
  const int options = CMARK_OPT_DEFAULT | CMARK_OPT_UNSAFE;  // our own pages: their inline HTML is kept
  std::unique_ptr<cmark_parser, CmarkDeleter> parser(cmark_parser_new(options));
  for (const char* name : {"table", "autolink", "strikethrough"}) {
    if (cmark_syntax_extension* e = cmark_find_syntax_extension(name)) cmark_parser_attach_syntax_extension(parser.get(), e);
  }
  cmark_parser_feed(parser.get(), markdown.data(), markdown.size());
  std::unique_ptr<cmark_node, CmarkDeleter> document(cmark_parser_finish(parser.get()));
  char* html = cmark_render_html(document.get(), options, cmark_parser_get_syntax_extensions(parser.get()));
  std::string out(html);
  std::free(html);
  return out;
}

}  // namespace

std::string headingAnchor(const std::string& text) {
  std::string anchor;
  for (std::size_t i = 0; i < text.size();) {
    const char32_t cp = nextCodePoint(text, i);
    if (cp < 0x80) {
      const char c = static_cast<char>(cp);
      if (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-') {
        anchor += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      } else if (c == ' ') {
        anchor += '-';
      }
    } else if (keptInAnchor(cp)) {
      // Lower case for the two alphabets our headings use beyond ASCII (Latin-1, Greek).
      if ((cp >= 0xC0 && cp <= 0xDE) || (cp >= 0x391 && cp <= 0x3A9)) {
        appendUtf8(anchor, cp + 0x20);
      } else {
        appendUtf8(anchor, cp);
      }
    }
  }
  return anchor;
}

std::string markdownPage(const std::string& markdown, const std::string& title) {
  std::string body = renderMarkdown(markdown);
  // Anchors on the headings, repeated ones numbered as GitHub numbers them.
  static const std::regex heading("<h([1-6])>([\\s\\S]*?)</h\\1>");
  std::map<std::string, int> seen;
  std::string with_ids;
  std::size_t last = 0;
  for (auto it = std::sregex_iterator(body.begin(), body.end(), heading); it != std::sregex_iterator(); ++it) {
    const std::smatch& m = *it;
    std::string id = headingAnchor(textOf(m[2].str()));
    const int n = seen[id]++;
    if (n > 0) id.append("-").append(std::to_string(n));
    with_ids.append(body, last, static_cast<std::size_t>(m.position(0)) - last);
    with_ids.append("<h").append(m[1].str()).append(" id=\"").append(escapeMarkup(id)).append("\">");
    with_ids.append(m[2].str()).append("</h").append(m[1].str()).append(">");
    last = static_cast<std::size_t>(m.position(0) + m.length(0));
  }
  with_ids.append(body, last);
  // Links to the other pages: X.md -> X.html (not absolute or external addresses).
  static const std::regex page_link("href=\"((?![a-z]+:|/)[^\"#]*)\\.md(#[^\"]*)?\"");
  body = std::regex_replace(with_ids, page_link, "href=\"$1.html$2\"");
  std::ostringstream h;
  h << "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
       "<meta name=\"viewport\" content=\"width=device-width\"><title>"
    << escapeMarkup(title)
    << "</title><style>body{font-family:sans-serif;font-size:14px;max-width:980px;margin:1em auto;padding:0 12px;"
       "color:#222;line-height:1.45}table{border-collapse:collapse;display:block;max-width:100%;overflow-x:auto}"
       "td,th{border:1px solid #ccc;padding:3px 6px;vertical-align:top}th{background:#f0f0f0}"
       "pre{background:#f6f6f6;padding:8px;overflow-x:auto}code{background:#f6f6f6}img{max-width:100%}"
       "h2{border-bottom:1px solid #ddd}</style></head><body>\n"
    << body << "</body></html>\n";
  return h.str();
}

int renderDocs(const fs::path& docs_dir, const fs::path& out_dir) {
  int pages = 0;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(docs_dir, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    if (!it->is_regular_file()) continue;
    const fs::path rel = fs::relative(it->path(), docs_dir);
    fs::path target = out_dir / rel;
    fs::create_directories(target.parent_path(), ec);
    if (ec) throw InputError("out_dir", "cannot create '" + target.parent_path().string() + "': " + ec.message());
    if (rel.extension() == ".md") {
      std::ifstream in(it->path());
      std::stringstream text;
      text << in.rdbuf();
      target.replace_extension(".html");
      std::ofstream out(target);
      out << markdownPage(text.str(), "bioaware: " + rel.generic_string());
      if (!out) throw InputError("out_dir", "cannot write '" + target.string() + "'");
      ++pages;
    } else {
      fs::copy_file(it->path(), target, fs::copy_options::overwrite_existing, ec);
      if (ec) throw InputError("out_dir", "cannot write '" + target.string() + "': " + ec.message());
    }
  }
  return pages;
}

}  // namespace bioaware::reproduce
