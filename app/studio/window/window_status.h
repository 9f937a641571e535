#pragma once
// What the window says about the open document: its title (with * when unsaved), the status
// line (the sequence or set, and which sequence the current frame belongs to) and the settings
// dock's line about the result (none yet, up to date, out of date).
#include <QString>

namespace studio {

class Document;

struct WindowStatus {
    QString title;
    QString statusLine;
    QString resultLine;
    bool resultOutOfDate = false;
};

WindowStatus describeWindowStatus(const Document& document, int frame);

}  // namespace studio
