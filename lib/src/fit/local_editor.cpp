// Local edits: weight changes faded out with the geodesic distance from the handles (see the header).
#include "sparsedg/fit/local_editor.h"

#include "local_editor_impl.h"

namespace sdg {

LocalEditor::LocalEditor(const PoseModel& model) : impl_(std::make_unique<Impl>(model)) {}
LocalEditor::~LocalEditor() = default;
LocalEditor::LocalEditor(LocalEditor&&) noexcept = default;
LocalEditor& LocalEditor::operator=(LocalEditor&&) noexcept = default;

void LocalEditor::prepare() const { impl_->prepare(); }

Eigen::VectorXd LocalEditor::falloff(const std::vector<int>& centres, double radius) const {
    return impl_->falloff(centres, radius);
}
Eigen::MatrixXd LocalEditor::vertexFalloffs(const std::vector<int>& centres, double radius) const {
    return impl_->vertexFalloffs(centres, radius);
}
Eigen::RowVectorXd LocalEditor::features(const EditedPose& pose) const { return impl_->features(pose); }
Positions LocalEditor::pose(const EditedPose& pose) const { return impl_->pose(pose, false); }
Positions LocalEditor::previewPose(const EditedPose& pose) const { return impl_->pose(pose, true); }
Eigen::VectorXd LocalEditor::carriedShare(const LocalEdit& edit) const {
    const auto shape = impl_->shape(edit);
    Positions unit = Positions::Zero(static_cast<Eigen::Index>(edit.centres.size() + edit.holds.size()), 3);
    unit.col(0).setOnes();  // the carry is linear: a unit offset at every handle gives the coefficients' sums
    return shape->field(unit).col(0);
}

}  // namespace sdg
