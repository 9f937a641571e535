#include "window/help_menu.h"

#include <QAction>
#include <QCoreApplication>
#include <QDesktopServices>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileInfo>
#include <QHeaderView>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QStringList>
#include <QTableWidget>
#include <QTextBrowser>
#include <QVBoxLayout>

#include "window/about_text.h"
#include "window/shortcut_table.h"

namespace studio {

QString findDocsFolder() {
    QStringList candidates;
    candidates << qEnvironmentVariable("SPARSEDG_DOCS_DIR");
    const QString appDir = QCoreApplication::applicationDirPath();
    const bool inBuildTree = QFileInfo(appDir).canonicalFilePath() == QFileInfo(QStringLiteral(SPARSEDG_BUILD_BIN_DIR)).canonicalFilePath();
    if (inBuildTree) candidates << QStringLiteral(SPARSEDG_DOCS_SOURCE_DIR);
    candidates << QStringLiteral(SPARSEDG_DOCS_INSTALL_DIR) << QStringLiteral(SPARSEDG_DOCS_SOURCE_DIR);
    for (const QString& c : candidates)
        if (!c.isEmpty() && QFileInfo(QDir(c).filePath(QStringLiteral("studio.md"))).isFile())
            return QDir::cleanPath(QFileInfo(c).absoluteFilePath());
    return {};
}

HelpMenu::HelpMenu(QMainWindow* window)
    : QObject(window), window_(window), opener_([](const QUrl& url) { return QDesktopServices::openUrl(url); }) {
    shortcuts_ = new QAction(tr("&Keyboard Shortcuts"), this);
    shortcuts_->setObjectName(QStringLiteral("shortcutsAction"));
    connect(shortcuts_, &QAction::triggered, this, &HelpMenu::showShortcuts);
    guide_ = new QAction(tr("Studio &User Guide"), this);
    guide_->setObjectName(QStringLiteral("userGuideAction"));
    guide_->setShortcut(QKeySequence::HelpContents);
    guide_->setToolTip(tr("Open docs/studio.md, the studio's guide, with the desktop's viewer"));
    connect(guide_, &QAction::triggered, this, [this]() { open(QStringLiteral("studio.md")); });
    docsFolder_ = new QAction(tr("&Documentation Folder"), this);
    docsFolder_->setObjectName(QStringLiteral("docsFolderAction"));
    docsFolder_->setToolTip(tr("Open the folder of the documentation (CLI, Python, Blender, formats, method)"));
    connect(docsFolder_, &QAction::triggered, this, [this]() { open(QString()); });
    about_ = new QAction(tr("&About SparseDG Studio"), this);
    about_->setObjectName(QStringLiteral("aboutAction"));
    about_->setMenuRole(QAction::AboutRole);
    connect(about_, &QAction::triggered, this, &HelpMenu::showAbout);
}

void HelpMenu::addTo(QMenu* menu) {
    menu->addAction(shortcuts_);
    menu->addAction(guide_);
    menu->addAction(docsFolder_);
    menu->addSeparator();
    menu->addAction(about_);
}

void HelpMenu::open(const QString& relativePath) {
    const QString folder = findDocsFolder();
    if (folder.isEmpty()) {
        emit notice(tr("The documentation was not found (set SPARSEDG_DOCS_DIR to its folder)"), 8000);
        return;
    }
    const QString path = relativePath.isEmpty() ? folder : QDir(folder).filePath(relativePath);
    if (!opener_(QUrl::fromLocalFile(path)))
        emit notice(tr("Could not open %1").arg(QDir::toNativeSeparators(path)), 8000);
}

namespace {

// A non-modal dialog of the window with `content` and a Close button, deleted when closed.
QDialog* newDialog(QWidget* parent, const QString& name, const QString& title, QWidget* content) {
    auto* dialog = new QDialog(parent);
    dialog->setObjectName(name);
    dialog->setWindowTitle(title);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    auto* layout = new QVBoxLayout(dialog);
    content->setParent(dialog);
    layout->addWidget(content);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, dialog);
    QObject::connect(buttons, &QDialogButtonBox::rejected, dialog, &QDialog::close);
    layout->addWidget(buttons);
    return dialog;
}

}  // namespace

void HelpMenu::showShortcuts() {
    if (!shortcutsDialog_) {
        auto* table = new QTableWidget;
        table->setObjectName(QStringLiteral("shortcutTable"));
        table->setEditTriggers(QAbstractItemView::NoEditTriggers);
        table->setHorizontalHeaderLabels({});
        table->verticalHeader()->hide();
        shortcutsDialog_ = newDialog(window_, QStringLiteral("shortcutsDialog"), tr("Keyboard Shortcuts"), table);
        shortcutsDialog_->resize(620, 560);
    }
    // Made again at each showing: the table follows the menus (and the docs' copy of it, docs/studio.md).
    auto* table = shortcutsDialog_->findChild<QTableWidget*>(QStringLiteral("shortcutTable"));
    const QList<ShortcutRow> rows = shortcutRows(window_->menuBar());
    table->clear();
    table->setColumnCount(3);
    table->setRowCount(static_cast<int>(rows.size()));
    table->setHorizontalHeaderLabels({tr("Menu"), tr("Command"), tr("Shortcut")});
    for (int i = 0; i < rows.size(); ++i) {
        table->setItem(i, 0, new QTableWidgetItem(rows[i].menu));
        table->setItem(i, 1, new QTableWidgetItem(rows[i].command));
        table->setItem(i, 2, new QTableWidgetItem(rows[i].shortcut));
    }
    table->resizeColumnsToContents();
    table->horizontalHeader()->setStretchLastSection(true);
    shortcutsDialog_->show();
    shortcutsDialog_->raise();
}

void HelpMenu::showAbout() {
    if (!aboutDialog_) {
        auto* text = new QTextBrowser;
        text->setObjectName(QStringLiteral("aboutText"));
        text->setOpenExternalLinks(true);
        text->setHtml(aboutText());
        aboutDialog_ = newDialog(window_, QStringLiteral("aboutDialog"), tr("About SparseDG Studio"), text);
        aboutDialog_->resize(560, 520);
    }
    aboutDialog_->show();
    aboutDialog_->raise();
}

}  // namespace studio
