#pragma once
// The thread count of OpenMP loops and Eigen's products, set for the lifetime of the object.

namespace sdg {

class ThreadScope {
public:
    explicit ThreadScope(int threads);  // 0: leave it as it is (all cores)
    ~ThreadScope();
    ThreadScope(const ThreadScope&) = delete;
    ThreadScope& operator=(const ThreadScope&) = delete;

private:
    int previous_;
};

}  // namespace sdg
