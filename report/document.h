// The report as a list of blocks (headings, paragraphs, lists, tables,
// figures), rendered once as markdown and once as self-contained HTML
// (figures read from the report's folder and embedded as data URIs). A
// table cell may carry a mark (a verdict's agree / disagree / no claim)
// that the HTML shows as the cell's colour; markdown shows the text only.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "analysis/theory_comparison.h"

namespace drumseg::report {

enum class Mark { none, agree, disagree, no_claim };
// agree, disagree; no_claim for "no convection measured"; none otherwise.
Mark mark_of(analysis::Verdict v);

struct Cell {
  std::string text;
  Mark mark = Mark::none;
  std::string image;  // shown above the text: a path relative to the report (empty: none)
  Cell(std::string t, Mark m = Mark::none) : text(std::move(t)), mark(m) {}
  Cell(const char* t) : text(t) {}
  static Cell with_image(std::string image, std::string t) {
    Cell c(std::move(t));
    c.image = std::move(image);
    return c;
  }
};
using Row = std::vector<Cell>;

struct Block {
  enum class Kind { h1, h2, h3, para, note, table, figure, list };
  Kind kind = Kind::para;
  std::string text;  // heading, paragraph, figure caption
  std::vector<std::string> header;
  std::vector<Row> rows;
  std::vector<std::string> items;
  std::string image;  // figure: path relative to the report
  std::string extra;  // figure: other files (SVG)
};

class Document {
 public:
  void h1(std::string t) { add(Block::Kind::h1, std::move(t)); }
  void h2(std::string t) { add(Block::Kind::h2, std::move(t)); }
  void h3(std::string t) { add(Block::Kind::h3, std::move(t)); }
  void para(std::string t) { add(Block::Kind::para, std::move(t)); }
  // A paragraph the HTML sets apart (a caveat the reader must not miss).
  void note(std::string t) { add(Block::Kind::note, std::move(t)); }
  void list(std::vector<std::string> items);
  void table(std::vector<std::string> header, std::vector<Row> rows);
  void figure(std::string image, std::string caption, std::string extra);

  std::string markdown() const;
  std::string html(const std::filesystem::path& base, const std::string& title) const;
  const std::vector<Block>& blocks() const { return blocks_; }

 private:
  void add(Block::Kind k, std::string t);
  std::vector<Block> blocks_;
};

std::string html_escape(const std::string& s);
std::string base64(const std::string& bytes);

}  // namespace drumseg::report
