#include "document.h"

#include <cctype>
#include <fstream>
#include <sstream>

namespace drumseg::report {

namespace fs = std::filesystem;

namespace {

// Text as markdown shows it and no more: HTML in a run's name (<img
// onerror=...>) is shown, not run, by viewers that pass HTML through; a
// newline cannot start a heading or a list of its own; "[x](javascript:...)"
// is no link and three backticks open no code block. Only a '<' that can
// open a tag (CommonMark: a letter, '/', '!' or '?' next), an '&' that can
// open an entity, the ']' of "](" and a backtick of three are escaped, so
// "Q̄ < 0", "x & y", "[0, 1]" and the report's own `code` read as written.
std::string md_text(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    const unsigned char next = i + 1 < s.size() ? static_cast<unsigned char>(s[i + 1]) : 0;
    if (c == '<' && (std::isalpha(next) || next == '/' || next == '!' || next == '?')) out += "&lt;";
    else if (c == '&' && (std::isalnum(next) || next == '#')) out += "&amp;";
    else if (c == ']' && next == '(') out += "\\]";
    else if (c == '`' && s.compare(i, 3, "```") == 0) out += "\\`";
    else if (c == '\n' || c == '\r') out += ' ';
    else out += c;
  }
  return out;
}

// A paragraph or list item that starts with what would open a block of its
// own (a heading, quote, list, rule or fence) starts with it escaped.
std::string md_block(const std::string& s) {
  std::string out = md_text(s);
  const size_t first = out.find_first_not_of(' ');
  if (first != std::string::npos && std::string("#>-+*=_~").find(out[first]) != std::string::npos)
    out.insert(first, "\\");
  return out;
}

std::string md_cell(const std::string& s) {
  std::string out;
  for (const char c : md_text(s)) {
    if (c == '|') out += "\\|";
    else out += c;
  }
  return out;
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const char* css_class(Mark m) {
  switch (m) {
    case Mark::agree: return " class=\"agree\"";
    case Mark::disagree: return " class=\"disagree\"";
    case Mark::no_claim: return " class=\"none\"";
    case Mark::none: return "";
  }
  return "";
}

// Fits any width from a phone's to a wide screen without scrolling the page
// sideways: images shrink to their box, cells wrap at words, and a table
// wider than the page (16 columns at 800 px) scrolls in its own box.
const char* kStyle =
    "body{font-family:'DejaVu Sans',Helvetica,Arial,sans-serif;max-width:1250px;margin:2em auto;padding:0 1em;"
    "color:#222;line-height:1.45;overflow-wrap:break-word}\n"
    "h1{border-bottom:2px solid #444}h2{border-bottom:1px solid #bbb;margin-top:2em}\n"
    "img{max-width:100%;height:auto}\n"
    "div.table{max-width:100%;overflow-x:auto}\n"
    "table{border-collapse:collapse;margin:0.6em 0 1.2em 0;font-size:0.9em}\n"
    "th,td{border:1px solid #bbb;padding:3px 8px;text-align:left;vertical-align:top;overflow-wrap:break-word}\n"
    "td img.thumb{display:block;width:100%;max-width:220px;min-width:60px}\n"
    "th{background:#eef1f5}tr:nth-child(even) td{background:#fafafa}\n"
    "td.agree{background:#d9f2d9 !important;font-weight:bold}\n"
    "td.disagree{background:#f8d4d0 !important;font-weight:bold}\n"
    "td.none{background:#f4efd2 !important}\n"
    "figure{margin:1em 0 2em 0}figure img{max-width:100%;border:1px solid #ddd}\n"
    "figcaption{font-size:0.9em;color:#444;margin-top:0.3em}\n"
    ".note{background:#fff7e0;border-left:4px solid #e0a800;padding:0.5em 1em}\n";

void markdown_table(std::ostream& out, const Block& b) {
  out << "|";
  for (const auto& h : b.header) out << " " << md_cell(h) << " |";
  out << "\n|";
  for (size_t k = 0; k < b.header.size(); ++k) out << " --- |";
  out << "\n";
  for (const auto& row : b.rows) {
    out << "|";
    for (const auto& c : row)
      out << " " << (c.image.empty() ? "" : "![](" + c.image + ") ") << md_cell(c.text) << " |";
    out << "\n";
  }
  out << "\n";
}

std::string data_uri(const fs::path& file) {
  const std::string ext = file.extension().string();
  const std::string mime = ext == ".gif" ? "image/gif" : ext == ".svg" ? "image/svg+xml" : "image/png";
  return "data:" + mime + ";base64," + base64(slurp(file));
}

void html_table(std::ostream& out, const Block& b, const fs::path& base) {
  out << "<div class=\"table\"><table>\n<tr>";
  for (const auto& h : b.header) out << "<th>" << html_escape(h) << "</th>";
  out << "</tr>\n";
  for (const auto& row : b.rows) {
    out << "<tr>";
    for (const auto& c : row) {
      out << "<td" << css_class(c.mark) << ">";
      if (!c.image.empty())
        out << "<img class=\"thumb\" alt=\"" << html_escape(c.text) << "\" src=\"" << data_uri(base / c.image) << "\">";
      out << html_escape(c.text) << "</td>";
    }
    out << "</tr>\n";
  }
  out << "</table></div>\n";
}

void html_figure(std::ostream& out, const Block& b, const fs::path& base) {
  out << "<figure><img alt=\"" << html_escape(b.text) << "\" src=\"" << data_uri(base / b.image)
      << "\"><figcaption>" << html_escape(b.text) << "</figcaption></figure>\n";
}

}  // namespace

Mark mark_of(analysis::Verdict v) {
  switch (v) {
    case analysis::Verdict::agree: return Mark::agree;
    case analysis::Verdict::disagree: return Mark::disagree;
    case analysis::Verdict::no_convection_measured: return Mark::no_claim;
    default: return Mark::none;
  }
}

void Document::list(std::vector<std::string> items) {
  Block b;
  b.kind = Block::Kind::list;
  b.items = std::move(items);
  blocks_.push_back(std::move(b));
}

void Document::table(std::vector<std::string> header, std::vector<Row> rows) {
  Block b;
  b.kind = Block::Kind::table;
  b.header = std::move(header);
  b.rows = std::move(rows);
  blocks_.push_back(std::move(b));
}

void Document::figure(std::string image, std::string caption, std::string extra) {
  Block b;
  b.kind = Block::Kind::figure;
  b.image = std::move(image);
  b.text = std::move(caption);
  b.extra = std::move(extra);
  blocks_.push_back(std::move(b));
}

void Document::add(Block::Kind k, std::string t) {
  Block b;
  b.kind = k;
  b.text = std::move(t);
  blocks_.push_back(std::move(b));
}

std::string Document::markdown() const {
  std::ostringstream out;
  for (const Block& b : blocks_) {
    switch (b.kind) {
      case Block::Kind::h1: out << "# " << md_text(b.text) << "\n\n"; break;
      case Block::Kind::h2: out << "## " << md_text(b.text) << "\n\n"; break;
      case Block::Kind::h3: out << "### " << md_text(b.text) << "\n\n"; break;
      case Block::Kind::para:
      case Block::Kind::note: out << md_block(b.text) << "\n\n"; break;
      case Block::Kind::list:
        for (const auto& i : b.items) out << "- " << md_block(i) << "\n";
        out << "\n";
        break;
      case Block::Kind::table: markdown_table(out, b); break;
      case Block::Kind::figure:
        out << "![" << md_text(b.text) << "](" << md_text(b.image) << ")\n\n" << md_text(b.text);
        if (!b.extra.empty()) out << " (also " << md_text(b.extra) << ")";
        out << "\n\n";
        break;
    }
  }
  return out.str();
}

std::string Document::html(const fs::path& base, const std::string& title) const {
  std::ostringstream out;
  out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>" << html_escape(title)
      << "</title>\n<style>\n" << kStyle << "</style>\n</head>\n<body>\n";
  for (const Block& b : blocks_) {
    switch (b.kind) {
      case Block::Kind::h1: out << "<h1>" << html_escape(b.text) << "</h1>\n"; break;
      case Block::Kind::h2: out << "<h2>" << html_escape(b.text) << "</h2>\n"; break;
      case Block::Kind::h3: out << "<h3>" << html_escape(b.text) << "</h3>\n"; break;
      case Block::Kind::para: out << "<p>" << html_escape(b.text) << "</p>\n"; break;
      case Block::Kind::note: out << "<p class=\"note\">" << html_escape(b.text) << "</p>\n"; break;
      case Block::Kind::list:
        out << "<ul>\n";
        for (const auto& i : b.items) out << "<li>" << html_escape(i) << "</li>\n";
        out << "</ul>\n";
        break;
      case Block::Kind::table: html_table(out, b, base); break;
      case Block::Kind::figure: html_figure(out, b, base); break;
    }
  }
  out << "</body>\n</html>\n";
  return out.str();
}

std::string html_escape(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string base64(const std::string& bytes) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    for (int s = 18; s >= 0; s -= 6) out += k[(v >> s) & 63];
  }
  if (i < bytes.size()) {
    unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += k[(v >> 18) & 63];
    out += k[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? k[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

}  // namespace drumseg::report
