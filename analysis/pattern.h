// The classifier's names, each with its words once: the paper's combined
// segregation pattern (structure and roll) and the bed's structure alone.
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <string_view>

namespace drumseg::analysis {

enum class Pattern { bne, rbne, dumpling, ccw_two_eye, cw_two_eye, mixed };
inline constexpr Pattern kPatterns[] = {Pattern::bne,         Pattern::rbne,       Pattern::dumpling,
                                        Pattern::ccw_two_eye, Pattern::cw_two_eye, Pattern::mixed};

enum class Structure { bne, rbne, dumpling, two_eye, mixed };
inline constexpr Structure kStructureCalls[] = {Structure::bne, Structure::rbne, Structure::dumpling,
                                                Structure::two_eye, Structure::mixed};

// "bne", "rbne", "dumpling", "ccw-two-eye", "cw-two-eye", "mixed".
const char* to_string(Pattern p);
// "bne", "rbne", "dumpling", "two-eye", "mixed".
const char* to_string(Structure s);
std::ostream& operator<<(std::ostream& out, Pattern p);
std::ostream& operator<<(std::ostream& out, Structure s);
// The inverses; nothing for another text.
std::optional<Pattern> pattern_from(std::string_view text);
std::optional<Structure> structure_from(std::string_view text);

// The pattern for a reader who does not know the abbreviations, e.g.
// "Brazil-nut: heavy grains at the bottom, light on top".
const char* pattern_words(Pattern p);

// The structure a pattern names (both two-eyes: two-eye).
Structure structure_of(Pattern p);

}  // namespace drumseg::analysis
