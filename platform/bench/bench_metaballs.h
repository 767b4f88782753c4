// `shizuku-bench metaballs`: the marching-cubes envelope's cost and volume error at several
// cell sizes beside the model's own geometry (bench_metaballs.cpp says what is measured).
#pragma once

namespace shizuku {
namespace bench {

int RunMetaballs(int argc, char** argv);

}  // namespace bench
}  // namespace shizuku
