#include "window/shortcut_table.h"

#include <QAction>
#include <algorithm>
#include <QKeySequence>
#include <QMenu>
#include <QMenuBar>
#include <QStringList>

namespace studio {

namespace {

// "&Open Sequence Folder..." -> "Open Sequence Folder..." ("&&" is a literal &).
QString plainText(QString text) {
    text.replace(QStringLiteral("&&"), QStringLiteral("\x01"));
    text.remove(QLatin1Char('&'));
    text.replace(QStringLiteral("\x01"), QStringLiteral("&"));
    return text;
}

void collect(const QMenu* menu, const QString& path, QList<ShortcutRow>& rows) {
    for (QAction* action : menu->actions()) {
        if (action->isSeparator()) continue;
        if (QMenu* sub = action->menu()) {
            const QString subPath = path + QStringLiteral(" > ") + plainText(sub->title());
            const QString summary = action->property(kShortcutSummary).toString();
            if (!summary.isEmpty()) rows.append({path, plainText(sub->title()), summary});
            else collect(sub, subPath, rows);
            continue;
        }
        QStringList keys;
        for (const QKeySequence& k : action->shortcuts()) keys << k.toString(QKeySequence::PortableText);
        if (keys.isEmpty()) continue;
        const ShortcutRow row{path, plainText(action->text()), keys.join(QStringLiteral(", "))};
        const bool seen = std::any_of(rows.begin(), rows.end(), [&row](const ShortcutRow& r) {
            return r.command == row.command && r.shortcut == row.shortcut;
        });
        if (!seen) rows.append(row);  // an action in two menus is listed once
    }
}

}  // namespace

QList<ShortcutRow> shortcutRows(const QMenuBar* menuBar) {
    QList<ShortcutRow> rows;
    for (QAction* top : menuBar->actions())
        if (QMenu* menu = top->menu()) collect(menu, plainText(menu->title()), rows);
    return rows;
}

QString shortcutMarkdown(const QList<ShortcutRow>& rows) {
    QString text = QStringLiteral("| Menu | Command | Shortcut |\n|---|---|---|\n");
    for (const ShortcutRow& r : rows)
        text += QStringLiteral("| %1 | %2 | %3 |\n").arg(r.menu, r.command, r.shortcut);
    return text;
}

}  // namespace studio
