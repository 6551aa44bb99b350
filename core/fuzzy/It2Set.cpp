#include "fuzzy/It2Set.h"

namespace sa {

It2Set makeIt2Triangle(double c, double w, double fou) {
    // Same apex and height for both: with the lower support inside the upper
    // one, lower(x) <= upper(x) holds everywhere (Fig. 2's footprint).
    const double wu = w * (1.0 + fou);
    const double wl = w * (1.0 - fou);
    It2Set s;
    s.upper = Triangle{c - wu, c, c + wu, 1.0, false, false};
    s.lower = Triangle{c - wl, c, c + wl, 1.0, false, false};
    return s;
}

}  // namespace sa
