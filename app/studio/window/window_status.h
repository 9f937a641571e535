#pragma once
// What the window says about the open document: its title (with * when unsaved), the status
// line (the sequence or set, and which sequence the current frame belongs to) and the settings
// dock's line about the result (none yet, up to date, out of date), which follows the last run
// of Decompose: running, cancelled, failed or finished.
#include <QString>

namespace studio {

class Document;

struct WindowStatus {
    QString title;
    QString statusLine;
    QString resultLine;
    bool resultOutOfDate = false;
};

// The last decomposition run of the open sequence (Idle: none since it was opened).
enum class RunState { Idle, Running, Cancelled, Failed, Finished };

WindowStatus describeWindowStatus(const Document& document, int frame, RunState run = RunState::Idle);

}  // namespace studio
