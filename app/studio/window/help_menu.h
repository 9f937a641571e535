#pragma once
// The Help menu: Keyboard Shortcuts (the window's actions with a shortcut, shortcut_table.h, in a
// non-modal dialog), User Guide and Documentation Folder (docs/studio.md and docs/, opened by the
// desktop; the opener is injectable for tests) and About (about_text.h).
#include <QDialog>
#include <QObject>
#include <QPointer>
#include <QString>
#include <QUrl>
#include <functional>

class QAction;

class QMainWindow;
class QMenu;

namespace studio {

// The documentation folder: SPARSEDG_DOCS_DIR, the source tree's docs/ when run from the build
// tree, else the installed one; empty when none holds studio.md.
QString findDocsFolder();

class HelpMenu : public QObject {
    Q_OBJECT
public:
    explicit HelpMenu(QMainWindow* window);
    void addTo(QMenu* menu);

    using UrlOpener = std::function<bool(const QUrl&)>;
    void setUrlOpener(UrlOpener opener) { opener_ = std::move(opener); }  // default: QDesktopServices

    QAction* shortcutsAction() const { return shortcuts_; }
    QAction* guideAction() const { return guide_; }
    QAction* docsFolderAction() const { return docsFolder_; }
    QAction* aboutAction() const { return about_; }
    QDialog* shortcutsDialog() const { return shortcutsDialog_.data(); }
    QDialog* aboutDialog() const { return aboutDialog_.data(); }

signals:
    void notice(const QString& message, int milliseconds);

private:
    void showShortcuts();
    void showAbout();
    void open(const QString& relativePath);

    QMainWindow* window_;
    UrlOpener opener_;
    QAction* shortcuts_;
    QAction* guide_;
    QAction* docsFolder_;
    QAction* about_;
    QPointer<QDialog> shortcutsDialog_;
    QPointer<QDialog> aboutDialog_;
};

}  // namespace studio
