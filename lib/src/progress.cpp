#include "sparsedg/progress.h"

#include "sparsedg/errors.h"

namespace sdg {

void reportProgress(const ProgressCallback& callback, const ProgressInfo& info) {
    if (callback && !callback(info)) throw Cancelled();
}

}  // namespace sdg
