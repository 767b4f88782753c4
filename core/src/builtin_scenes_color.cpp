// The built-in scenes of colour (builtin_scenes.h): dyes carried, spread and mixed.
#include "builtin_scenes.h"

namespace shizuku {
namespace builtin {

// Colour (thesis 2.4.2): a blue stream lands off-centre in a glass of yellow water. The blue
// arrives where it lands and spreads from there (a green plume on the yellow, reaching the
// wall on that side first); then the glass is lifted and poured into a third glass, which
// fills with the mixture found at the outflow point.
const char kDyeMix[] =
    R"(# dye-mix: yellow water, a blue stream poured in, and a third glass filled from it.
#
# The mixing glass (r 3 at the bottom, 4 at the rim, h 10) holds 120 mL of yellow water
# (1-cm transmittance 1 0.9 0.1). The tap pours 60 mL of blue (0.1 0.2 1) 2 cm to the -x
# side of its axis from t = 0 to 1.5 s. The plume spreads (dye_diffusion 1 cm^2/s, the
# default); at 5 s the glass is lifted over the third glass and tipped towards +x, and the
# third glass fills with what pours from its rim. Two parts of yellow to one of blue give
# T1^(2/3) T2^(1/3) per channel, once mixed: (0.46, 0.54, 0.22), a yellowish green.

[scene]
name     = dye-mix
duration = 12
features = splash waves color
wave_grid = 8
dye_grid  = 8               # columns per side of each glass's dye grid (cost and error: docs/performance.md)
dye_layers = 2

[container mix]
shape         = frustum
radius_bottom = 3
radius_top    = 4
height        = 10
wall          = 0.2
position      = 0 5.2 0     # on the table: C.y = 10/2 + 0.2
volume        = 120
color         = 1 0.9 0.1 0.5
movable       = yes

[container third]
shape         = frustum
radius_bottom = 3
radius_top    = 4
height        = 10
wall          = 0.2
position      = 16 5.2 0
color         = 0.85 0.95 1 0.3

[source blue]
position = -2 22 0          # 2 cm to the -x side of the mixing glass's axis
rate     = 40               # mL/s: 60 mL in 1.5 s
color    = 0.1 0.2 1 0.6
open     = 0-1.5

# The mixing glass: t x y z theta phi psi (s, cm, degrees). theta < 0 tips it towards +x.
[track mix]
0      0   5.2  0     0  0  0   # on the table while the plume spreads
5.0    0   5.2  0     0  0  0
6.0    10  18   0     0  0  0   # lifted: its bottom (13) clears the third glass's rim (10.2)
7.5    11  18   0  -110  0  0   # tipped towards +x: the rim's low point is over the third glass
9.5    11  18   0  -110  0  0   # held while it empties
10.5   10  18   0     0  0  0   # upright again
12.0   0   5.2  0     0  0  0   # set down where it stood
)";

const size_t kDyeMixLength = sizeof kDyeMix - 1;

}  // namespace builtin
}  // namespace shizuku
