#pragma once
// The keyboard shortcuts, as one table made from the window's menus: every action with a shortcut,
// in menu order. Help > Keyboard Shortcuts shows it, and docs/studio.md holds the same table as
// Markdown (a GUI test compares them). A submenu whose actions come and go (Open Recent) carries
// its shortcuts as one row: the property kShortcutSummary on its menu action.
#include <QList>
#include <QString>

class QMenuBar;

namespace studio {

inline constexpr const char* kShortcutSummary = "shortcutSummary";

struct ShortcutRow {
    QString menu;      // "File", "Edit", "File > Open Recent"
    QString command;   // the action's text without its & marks
    QString shortcut;  // its shortcuts in the portable form, ", " between them ("Ctrl+Return, Ctrl+Enter")
};

QList<ShortcutRow> shortcutRows(const QMenuBar* menuBar);
// The rows as a Markdown table (Menu | Command | Shortcut).
QString shortcutMarkdown(const QList<ShortcutRow>& rows);

}  // namespace studio
