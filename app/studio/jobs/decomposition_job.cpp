#include "jobs/decomposition_job.h"

#include "sparsedg/pipeline/decompose.h"

namespace studio {

DecompositionJob::DecompositionJob(QObject* parent) : BackgroundJob(parent) {}

void DecompositionJob::start(std::shared_ptr<const sdg::MeshSequence> sequence,
                             const sdg::DecompositionSettings& settings) {
    BackgroundJob::start(
        tr("Decomposing (%1, K = %2)").arg(QString::fromUtf8(sdg::methodName(settings.method))).arg(settings.solver.components),
        [this, sequence, settings](const sdg::ProgressCallback& progress) -> Continuation {
            auto decomposition = std::make_shared<const sdg::Decomposition>(sdg::decompose(*sequence, settings, progress));
            auto bundle = analyseResult(decomposition, sequence.get(), progress);
            // Runs on the GUI thread, and only while this job still owns the run.
            return [this, bundle]() { emit resultReady(bundle); };
        });
}

}  // namespace studio
