#include "sparsedg/core/progress.h"

#include "sparsedg/core/errors.h"

namespace sdg {

void reportProgress(const ProgressCallback& callback, const ProgressInfo& info) {
    if (callback && !callback(info)) throw Cancelled();
}

}  // namespace sdg
