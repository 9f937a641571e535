#pragma once
// sdg::decompose on the thread pool, followed by the analysis the studio needs (result_bundle.h).
// Progress (stage, iteration, objective) and cancellation come from BackgroundJob; the result
// is handed over on the GUI thread through resultReady, only when the run completed.
#include <memory>

#include "jobs/background_job.h"
#include "document/result_bundle.h"
#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/core/mesh.h"

namespace studio {

class DecompositionJob : public BackgroundJob {
    Q_OBJECT
public:
    explicit DecompositionJob(QObject* parent = nullptr);

    void start(std::shared_ptr<const sdg::MeshSequence> sequence, const sdg::DecompositionSettings& settings);

signals:
    void resultReady(std::shared_ptr<const studio::ResultBundle> result);
};

}  // namespace studio
