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

}  // namespace sdg
