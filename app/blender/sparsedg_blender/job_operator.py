"""What the add-on's long operators share (Decompose Animation, Bake Marker Pose): the job runs on
a worker thread under a modal operator, with Blender's progress bar, a status text and Esc to
cancel, or at once where there is no window to be modal in (`blender -b`).

A subclass gives:
  prepare(context) -> job   (raises one of `prepare_errors`, whose message is reported)
  finish(context, job)      the operator's result once the job is done or cancelled
  progress_total()          the progress bar's end; progress(job) its value
  status_text(job)          what the status bar says meanwhile
and may give started(job) / ended(job). The job has run() (in this thread), start() (on a worker),
cancel() and done."""
import bpy


class BackgroundJobOperator:
    prepare_errors = (ValueError,)
    timer_seconds = 0.2

    def started(self, job):
        pass

    def ended(self, job):
        pass

    def _prepared(self, context):
        try:
            return self.prepare(context)
        except self.prepare_errors as error:
            self.report({"ERROR"}, "SparseDG: %s" % error)
            return None

    def execute(self, context):
        job = self._prepared(context)
        if job is None:
            return {"CANCELLED"}
        job.run()
        return self.finish(context, job)

    def invoke(self, context, event):
        if bpy.app.background or context.window is None:
            return self.execute(context)
        self.job = self._prepared(context)
        if self.job is None:
            return {"CANCELLED"}
        wm = context.window_manager
        wm.progress_begin(0, self.progress_total())
        self.timer = wm.event_timer_add(self.timer_seconds, window=context.window)
        wm.modal_handler_add(self)
        self.job.start()
        self.started(self.job)
        return {"RUNNING_MODAL"}

    def modal(self, context, event):
        job = self.job
        if event.type == "ESC" and event.value == "PRESS":
            job.cancel()
        if event.type != "TIMER":
            return {"PASS_THROUGH"}
        wm = context.window_manager
        wm.progress_update(self.progress(job))
        context.workspace.status_text_set(self.status_text(job) + " (Esc to cancel)")
        if not job.done:
            return {"PASS_THROUGH"}
        wm.event_timer_remove(self.timer)
        wm.progress_end()
        context.workspace.status_text_set(None)
        self.ended(job)
        return self.finish(context, job)
