#pragma once
// How far a drag should reach, from the data (issue 30 item 4): the region that moves with a
// vertex in the training frames is what the components that move it move. A component moves a
// vertex when, posed alone at weight 1 (pose/component_motion.h: the reference placement, so a
// limb it swings moves whole and the body it leaves stays), it displaces the vertex by at least
// `share` of its own largest displacement; the reach is the largest geodesic distance (heat
// method, at rest) from the vertex to any vertex one of those components displaces by that much,
// as a share of the rest diagonal. A hoof then reaches the hip its leg swings from, not a brush
// radius. For the local edit's radius (`fit --falloff`, the studio's drag); the default of `fit
// --handles` (fit/handle_plate.h) needs none: its carry spreads over the whole surface.
#include <Eigen/Core>
#include <memory>
#include <vector>

namespace sdg {

class PoseModel;

class DataReach {
public:
    // One pose per component (the displacements) and the geodesic factorisation, once.
    explicit DataReach(const PoseModel& model, double share = 0.1);
    ~DataReach();
    DataReach(DataReach&&) noexcept;
    DataReach& operator=(DataReach&&) noexcept;

    // The reach of a drag at `vertex` (share of the diagonal); NaN when no component moves it.
    // ParameterError for a vertex out of range.
    double radius(int vertex) const;
    // The components that move `vertex` (ascending).
    std::vector<int> components(int vertex) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace sdg
