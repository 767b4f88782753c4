// The built-in scenes of chemistry (builtin_scenes.h): acids and bases poured together.
#include "builtin_scenes.h"

namespace shizuku {
namespace builtin {

// After the thesis's pH experiment (figs 5.1, 5.2): a beaker of hydrochloric acid and one of
// sodium hydroxide, both with bromothymol blue, poured together; and an acetic acid
// titration from a burette with phenolphthalein.
const char kPhLab[] =
    R"(# ph-lab: acids and bases poured together, and a titration from a burette.
#
# Left: 50 mL of 0.1 M HCl with BTB (yellow) in the beaker `acid`. The beaker `base` holds
# 60 mL of 0.1 M NaOH with BTB (blue); from 2 s it is lifted and tipped over `acid`, which
# turns green at its equivalence point (50 mL of base) and blue past it.
# Right: the flask `titrand` holds 25 mL of 0.1 M acetic acid with phenolphthalein
# (colourless). The burette drips 0.1 M NaOH at 1 mL/s from 1 s to 31 s: the equivalence
# point (25 mL, pH 8.72) comes at 26 s, where it turns pink.

[scene]
name     = ph-lab
duration = 32
features = chemistry

[container acid]
shape         = frustum
radius_bottom = 3
radius_top    = 4
height        = 10
wall          = 0.2
position      = 0 5.2 0
volume        = 50
solution      = HCl 0.1, BTB 0.00005
color         = 1 1 1 0.3     # clear water: the colour is the indicator's

[container base]
shape         = frustum
radius_bottom = 3
radius_top    = 4
height        = 10
wall          = 0.2
position      = -14 5.2 0
volume        = 60
solution      = NaOH 0.1, BTB 0.00005
color         = 1 1 1 0.3
movable       = yes

[container titrand]
shape         = frustum
radius_bottom = 3
radius_top    = 2
height        = 9
wall          = 0.2
position      = 16 4.7 0
volume        = 25
solution      = CH3COOH 0.1, phenolphthalein 0.00005
color         = 1 1 1 0.3

[source burette]
position = 16 20 0
rate     = 1            # mL/s: 1 mL a second, 30 mL in all
solution = NaOH 0.1
color    = 1 1 1 0.3
open     = 1-31

# The base beaker: t x y z theta phi psi (s, cm, degrees). theta < 0 tips it towards +x.
[track base]
0      -14  5.2  0     0  0  0
2.0    -14  5.2  0     0  0  0
3.5    -10  18   0     0  0  0   # lifted: its bottom (13) clears the acid beaker's rim
5.5    -5   18   0  -110  0  0   # tipped towards +x: its rim's low point over the acid
9.5    -5   18   0  -110  0  0   # held while it empties
11.0   -10  18   0     0  0  0
13.0   -14  5.2  0     0  0  0   # set down where it stood
)";

const size_t kPhLabLength = sizeof kPhLab - 1;

}  // namespace builtin
}  // namespace shizuku
