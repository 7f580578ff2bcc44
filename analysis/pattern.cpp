#include "pattern.h"

namespace drumseg::analysis {

namespace {

struct PatternText {
  Pattern pattern;
  const char* name;
  const char* words;
  Structure structure;
};

constexpr PatternText kPatternTexts[] = {
    {Pattern::bne, "bne", "Brazil-nut: heavy grains at the bottom, light on top", Structure::bne},
    {Pattern::rbne, "rbne", "reverse Brazil-nut: heavy grains on top (as poured)", Structure::rbne},
    {Pattern::dumpling, "dumpling", "dumpling: a core of heavy grains inside the light ones, no roll",
     Structure::dumpling},
    {Pattern::ccw_two_eye, "ccw-two-eye", "counterclockwise two-eye: heavy grains in two eyes, a counterclockwise roll",
     Structure::two_eye},
    {Pattern::cw_two_eye, "cw-two-eye", "clockwise two-eye: heavy grains in two eyes, a clockwise roll",
     Structure::two_eye},
    {Pattern::mixed, "mixed", "mixed: no clear segregation pattern", Structure::mixed},
};

const PatternText& text_of(Pattern p) {
  for (const PatternText& t : kPatternTexts)
    if (t.pattern == p) return t;
  return kPatternTexts[5];  // unreachable: every Pattern is in the table
}

}  // namespace

const char* to_string(Pattern p) { return text_of(p).name; }
const char* pattern_words(Pattern p) { return text_of(p).words; }
Structure structure_of(Pattern p) { return text_of(p).structure; }

const char* to_string(Structure s) {
  switch (s) {
    case Structure::bne: return "bne";
    case Structure::rbne: return "rbne";
    case Structure::dumpling: return "dumpling";
    case Structure::two_eye: return "two-eye";
    case Structure::mixed: return "mixed";
  }
  return "mixed";
}

std::ostream& operator<<(std::ostream& out, Pattern p) { return out << to_string(p); }
std::ostream& operator<<(std::ostream& out, Structure s) { return out << to_string(s); }

std::optional<Pattern> pattern_from(std::string_view text) {
  for (const PatternText& t : kPatternTexts)
    if (text == t.name) return t.pattern;
  return std::nullopt;
}

std::optional<Structure> structure_from(std::string_view text) {
  for (const Structure s : kStructureCalls)
    if (text == to_string(s)) return s;
  return std::nullopt;
}

}  // namespace drumseg::analysis
