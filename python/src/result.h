#pragma once
// sparsedg.Result: a decomposition (the core's Decomposition, as `sparsedg decompose` saves it)
// with NumPy views of its arrays and the poses of the core's PoseModel, built on first use and
// kept (its factorisation is the costly part). Poses, fits and saving release the GIL; one pose
// at a time per result (PoseModel keeps the last pose's gradients).
#include <pybind11/pybind11.h>

#include <memory>
#include <mutex>

#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/fit/handle_plate.h"
#include "sparsedg/pose/pose_model.h"

namespace sdg::python {

namespace py = pybind11;

class Result {
public:
    explicit Result(Decomposition decomposition);

    const Decomposition& decomposition() const { return *decomposition_; }
    // Runs `use(model)` with the result's PoseModel (made on first use) and its lock held.
    // Call with the GIL released.
    template <typename Use>
    auto withModel(Use&& use) const -> decltype(use(std::declval<const PoseModel&>())) {
        std::lock_guard<std::mutex> lock(*mutex_);
        if (!model_) model_ = std::make_unique<PoseModel>(*decomposition_);
        return use(*model_);
    }
    // The same with the result's kept thin-plate carry too (fit/handle_plate.h: its factorisation
    // is kept while the handles stay on the same vertices).
    template <typename Use>
    auto withPlate(Use&& use) const -> decltype(use(std::declval<const PoseModel&>(), std::declval<const HandlePlate&>())) {
        std::lock_guard<std::mutex> lock(*mutex_);
        if (!model_) model_ = std::make_unique<PoseModel>(*decomposition_);
        if (!plate_) plate_ = std::make_unique<HandlePlate>(*model_);
        return use(*model_, *plate_);
    }

private:
    std::unique_ptr<Decomposition> decomposition_;  // PoseModel refers to it: its address stays
    mutable std::unique_ptr<PoseModel> model_;
    mutable std::unique_ptr<HandlePlate> plate_;  // refers to model_: declared after it, destroyed first
    std::unique_ptr<std::mutex> mutex_ = std::make_unique<std::mutex>();
};

void bindResult(py::module_& m);

}  // namespace sdg::python
