// clustering.refine: repairs the clusters of any clusterer. Splits clusters that merge a
// person with another person, a wall, a car or a trolley; takes floor returns out; joins
// the pieces of one person. The algorithm is pnlidar/clustering/cluster_refiner.h (core/); this is its contract.

#include <string>

#include "cluster_output.h"
#include "pnlidar/clustering/cluster_refiner.h"
#include "pnlidar/plugin.h"

namespace pnlidar::plugins {

namespace cs = clustering_support;

class RefineStage : public Stage {
 public:
  static void declare(Contract& c) {
    c.doc("Cluster refinement: splits people from what stands beside them, removes ground residue, joins pieces of one person")
        .category(Category::Clustering);
    c.input<ClusterList>("clusters", "clusters of any clusterer, with their cloud");
    c.output<ClusterList>("clusters", "the refined clusters over the same cloud (same pointer), smallest index first");
    declare_residue(c);
    declare_split(c);
    declare_join(c);
    c.param("min_points", 1).at_least(1).doc("refined clusters with fewer points are dropped");
  }

  static void validate(const Params& p, std::vector<ParamIssue>& issues) {
    if (const std::string problem = config_of(p).problem(); !problem.empty())
      issues.push_back(ParamIssue::from_named_problem(problem));
  }

  void open(StageContext&, const Params& p) override { refiner_ = refine::ClusterRefiner(config_of(p)); }

  void process(FrameContext& f) override {
    const auto in = f.in_ptr<ClusterList>("clusters");
    if (!in) throw std::runtime_error("no cluster list on input 'clusters'");
    if (!in->cloud) throw std::runtime_error("the input cluster list carries no cloud");
    if (in->offsets.empty() || in->offsets.front() != 0 || in->offsets.back() != in->indices.size())
      throw std::runtime_error("the input cluster list's offsets do not cover its indices");
    refiner_.refine(cs::view_of(*in->cloud), in->indices, in->offsets, refined_);
    total_.add(refiner_.last_stats());
    cs::emit_clusters(f, in->cloud, refined_, &in->header);
  }

  void close(StageContext& ctx) override {
    ctx.log().info("{} clusters in, {} out: {} split, {} body cuts, {} joins, {} ground-residue points, {} non-finite points",
                   total_.clusters_in, total_.clusters_out, total_.split_clusters, total_.body_cuts, total_.joins,
                   total_.residue_points, total_.non_finite_points);
  }

 private:
  static void declare_residue(Contract& c) {
    c.param("ground_residue", "drop").choices({"drop", "split", "off"})
        .doc("floor returns left in a cluster: removed as ground (drop), their own clusters (split), or left (off)");
    c.param<double>("residue_height", 0.08).above(0).unit("m")
        .doc("a point this close above its cluster's lowest point is floor, unless it has a higher point within residue_radius");
    c.param<double>("residue_min_width", 0.25).at_least(0).unit("m")
        .doc("a patch of such floor-level cells narrower than this (a foot in mid-stride) stays with the body");
    c.param<double>("residue_radius", 0.0).at_least(0).unit("m")
        .doc("how far a foot keeps the floor around it, in whole grid cells (0: only the floor in the foot's own cell)");
  }
  static void declare_split(Contract& c) {
    c.param("split", true).doc("cut clusters wider than a person at the saddles of their height map");
    c.param<double>("split_min_width", 0.8).above(0).unit("m")
        .doc("clusters whose footprint (extent along its principal axis) is at most this are never split");
    c.param<double>("min_prominence", 0.15).at_least(0).unit("m")
        .doc("a height-map peak this far above its saddle to a higher peak is an object of its own");
    c.param<double>("max_step", 0.35).above(0).unit("m")
        .doc("neighbouring cells whose tops differ more are not one surface (a trolley beside a person)");
    c.param<double>("cell_size", 0.08).above(0).unit("m").doc("top-down grid cell near the sensor");
    c.param<double>("azimuth_resolution_deg", 0.2).at_least(0).below(90).unit("deg")
        .doc("the sensor's horizontal step; cells widen to two steps at the cluster's range (VLP-16 at 10 Hz: 0.2)");
    c.param<double>("head_min_height", 0.9).unit("m").doc("lowest head above the cluster's lowest point (a child, a seated person)");
    c.param<double>("head_max_height", 2.3).unit("m").doc("highest head above the cluster's lowest point");
    c.param<double>("head_drop", 0.12).at_least(0).unit("m")
        .doc("a head stands at least this much above the mean height around it (shoulders); a flat top is no head");
    c.param<double>("body_radius", 0.4).above(0).unit("m").doc("a body cut keeps the cells this close to the head");
    c.param("min_part_points", 8).at_least(1).doc("smaller parts go back to the part they touch");
  }
  static void declare_join(Contract& c) {
    c.param("join", true).doc("join pieces of one person (torso and legs, the two sides of a ring border)");
    c.param<double>("join_gap", 0.15).at_least(0).unit("m").doc("largest horizontal gap between the pieces' boxes");
    c.param<double>("join_min_vertical_gap", 0.3).at_least(0).unit("m")
        .doc("largest vertical gap near the sensor; further out, the gap of two missing rings");
    c.param<double>("vertical_resolution_deg", 2.0).above(0).below(90).unit("deg")
        .doc("angle between laser rings (VLP-16 2.0, HDL-32E 1.33, HDL-64E 0.4)");
    c.param<double>("join_max_width", 0.8).above(0).unit("m").doc("the joined box's largest extent along x and along y");
    c.param<double>("join_max_height", 2.2).above(0).unit("m").doc("the joined box's largest height");
  }

  static refine::RefineConfig config_of(const Params& p) {
    refine::RefineConfig c;
    auto num = [&](const char* name, float& into) {
      if (p.has(name)) into = float(p.get<double>(name));
    };
    if (p.has("ground_residue")) {
      const std::string mode = p.get<std::string>("ground_residue");
      c.ground_residue = mode == "off" ? refine::ResidueMode::kOff : mode == "drop" ? refine::ResidueMode::kDrop
                                                                                    : refine::ResidueMode::kSplit;
    }
    num("residue_height", c.residue_height), num("residue_radius", c.residue_radius);
    num("residue_min_width", c.residue_min_width);
    if (p.has("split")) c.split = p.get<bool>("split");
    num("split_min_width", c.split_min_width), num("min_prominence", c.min_prominence), num("cell_size", c.cell_size);
    num("max_step", c.max_step);
    num("azimuth_resolution_deg", c.azimuth_resolution_deg), num("head_min_height", c.head_min_height);
    num("head_max_height", c.head_max_height), num("head_drop", c.head_drop), num("body_radius", c.body_radius);
    if (p.has("min_part_points")) c.min_part_points = std::size_t(p.get<std::int64_t>("min_part_points"));
    if (p.has("join")) c.join = p.get<bool>("join");
    num("join_gap", c.join_gap), num("join_min_vertical_gap", c.join_min_vertical_gap);
    num("vertical_resolution_deg", c.vertical_resolution_deg), num("join_max_width", c.join_max_width);
    num("join_max_height", c.join_max_height);
    if (p.has("min_points")) c.min_points = std::size_t(p.get<std::int64_t>("min_points"));
    return c;
  }

  refine::ClusterRefiner refiner_;
  refine::RefineStats total_;
  clustering::Clusters refined_;
};

}  // namespace pnlidar::plugins

PNLIDAR_PLUGIN(clustering_refine, "Cluster refinement: split merged people, remove ground residue, join pieces") {
  registrar.add<pnlidar::plugins::RefineStage>("clustering.refine");
}
