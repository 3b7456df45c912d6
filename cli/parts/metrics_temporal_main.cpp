// percept-metrics-temporal: `percept metric temporal` (optical flow: OpenCV's optflow and
// OpenImageIO), started by percept-metrics so that the other metrics load neither.
#include "percept/core/main.hpp"
#include "percept/metrics/temporal_commands.hpp"

int main(int argc, char** argv) {
  return percept::cli::run_main(argc, argv, percept::metrics::register_temporal_commands);
}
