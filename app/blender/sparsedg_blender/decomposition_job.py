"""A decomposition on a worker thread: sparsedg.decompose releases the GIL while the core
works, so Blender stays responsive; the progress callable records where it is and returns
False once cancel() was called, which stops the core (sparsedg.Cancelled)."""
import threading


class DecompositionJob:
    def __init__(self, sparsedg, sequence, settings, iterations=100):
        """`iterations`: the most outer iterations the settings allow (for the progress bar)."""
        self.sparsedg = sparsedg
        self.iterations = max(int(iterations), 1)
        self.sequence = sequence
        self.settings = dict(settings)
        self.stage, self.step, self.objective = "starting", 0, 0.0
        self.result = None
        self.error = None
        self._cancel = threading.Event()
        self._thread = None

    def progress(self, stage, step, objective):
        if stage != "component step":  # a cancellation poll within an iteration
            self.stage, self.step = stage, step
            if stage == "iteration":
                self.objective = objective
        return not self._cancel.is_set()

    def run(self):
        """Runs the decomposition here, to the end; the result or the error is kept."""
        try:
            self.result = self.sparsedg.decompose(self.sequence, progress=self.progress, **self.settings)
        except BaseException as error:  # Cancelled included; reported by the caller
            self.error = error

    def start(self):
        self._thread = threading.Thread(target=self.run, name="SparseDG decomposition", daemon=True)
        self._thread.start()

    def cancel(self):
        self._cancel.set()

    @property
    def cancelled(self):
        return isinstance(self.error, self.sparsedg.Cancelled)

    @property
    def done(self):
        return self._thread is None or not self._thread.is_alive()

    def wait(self, timeout=None):
        if self._thread is not None:
            self._thread.join(timeout)
        return self.done

    def fraction(self):
        """A share of the work done, for a progress bar: the iterations count, the earlier stages
        little."""
        if self.stage == "iteration":
            return 0.1 + 0.9 * min(self.step / self.iterations, 1.0)
        return {"preprocess": 0.01, "geodesics": 0.03, "features": 0.05, "init": 0.08}.get(self.stage, 0.0)
