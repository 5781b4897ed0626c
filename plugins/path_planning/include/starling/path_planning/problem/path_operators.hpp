#pragma once
// The GA's path mutations of Roberge et al. (2013), as the paper's GA uses them, for a path of a
// fixed number of waypoints. They act on the cartesian encoding's genotype (the waypoints
// themselves, interleaved x, y, z) and take start and goal from the problem's anchor:
//   path-delete-node  a random waypoint moves to the midpoint of its neighbours, so the path
//                     runs straight through where it was (the node is gone in all but name);
//   path-merge-nodes  two consecutive waypoints merge at their midpoint; the freed waypoint is
//                     deleted as above, between the merged node and the next;
//   path-add-node     the most redundant waypoint (nearest the line through its neighbours) is
//                     removed and a new one is inserted in a random segment, at a random point
//                     displaced sideways and vertically.
// Results are clamped into the genotype box. Other encodings are refused with a clear error.

#include "starling/core/registry.hpp"
#include "starling/core/variation.hpp"

namespace starling::path_planning {

class PathDeleteNode final : public VariationOperator {
  public:
    std::string name() const override { return "path-delete-node"; }
    void apply(std::span<double> genotype, const VariationContext& context,
               Random& random) const override;
};

class PathMergeNodes final : public VariationOperator {
  public:
    std::string name() const override { return "path-merge-nodes"; }
    void apply(std::span<double> genotype, const VariationContext& context,
               Random& random) const override;
};

class PathAddNode final : public VariationOperator {
  public:
    // spread: the largest sideways offset of the new node as a fraction of its segment's
    // horizontal length, and the largest vertical offset as a fraction of the z range.
    explicit PathAddNode(double spread = 0.5) : spread_(spread) {}
    std::string name() const override { return "path-add-node"; }
    void apply(std::span<double> genotype, const VariationContext& context,
               Random& random) const override;

  private:
    double spread_;
};

void register_path_operators(Registry& registry);

}  // namespace starling::path_planning
