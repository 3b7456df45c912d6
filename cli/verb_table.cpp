#include "verb_table.hpp"

namespace percept::cli {

const std::array<VerbEntry, 11> verb_table{{
    {"render", "Render the stimuli of a scene config", "percept-render"},
    {"preview",
     "Open a window on a scene: drag orbits, wheel dollies, arrows step, space plays, M switches "
     "method, Q quits",
     "percept-render"},
    {"fractalize", "Texture gallery, fractalization and study pairs", "percept-render"},
    {"metric", "GLCM, ACE, image-quality and temporal metrics of images", "percept-metrics"},
    {"stats", "Ranking statistics: Kendall's W, Thurstone, rank tests", "percept-analysis"},
    {"analyze", "Analyse a responses export into results.json, CSV tables and report.html",
     "percept-analysis"},
    {"plan",
     "Sample-size planner: simulated studies of a design analysed as percept analyze does (power "
     "per adjacent pair, interval widths, Kendall's W per participant count)",
     "percept-analysis"},
    {"serve", "Serve a ranking study over HTTP (SQLite or PostgreSQL storage)", "percept-server"},
    {"export", "Export the responses of a study database", "percept-server"},
    {"scene", "Scenes for external renderers", "percept-study"},
    {"study", "Build a whole study from one config: stimuli, manifest.json, study.json",
     "percept-study"},
}};

}  // namespace percept::cli
