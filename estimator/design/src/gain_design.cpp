// The observer-gain design's names, as the design file and the tools' options spell them. Apart
// from analysis.cpp so that a reader of those names (the design file, its fuzz target) does not
// compile the analysis.
#include <stdexcept>
#include <string>

#include "design/analysis.h"

namespace afo::design {

GainDesign parse_gain_design(const std::string& s) {
  if (s == "zero") return GainDesign::zero;
  if (s == "pole_placement") return GainDesign::pole_placement;
  if (s == "stabilised") return GainDesign::stabilised;
  if (s == "published") return GainDesign::published;
  throw std::invalid_argument("must be \"zero\", \"pole_placement\", \"stabilised\" or \"published\"");
}

const char* to_string(GainDesign g) {
  switch (g) {
    case GainDesign::zero: return "zero";
    case GainDesign::pole_placement: return "pole_placement";
    case GainDesign::stabilised: return "stabilised";
    case GainDesign::published: return "published";
  }
  return "?";
}

}  // namespace afo::design
