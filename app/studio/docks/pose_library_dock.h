#pragma once
// The pose library of the open result: save the edited pose (weights and local edits) under a name
// (a pose of that name is replaced), list (a pose with local edits has an icon and says how many
// in its tooltip), apply (it becomes the edited pose, edits included), rename (edit the name in the
// list), delete, and export every pose as OBJ into a folder. Changes go to the Document, which
// marks the result unsaved; the library reaches the file only with File > Save Result.
#include <QDockWidget>

class QLabel;
class QLineEdit;
class QListWidget;
class QListWidgetItem;
class QPushButton;

namespace studio {

class Document;

class PoseLibraryDock : public QDockWidget {
    Q_OBJECT
public:
    explicit PoseLibraryDock(Document* document, QWidget* parent = nullptr);

    QLineEdit* nameEdit() const { return name_; }
    QPushButton* saveButton() const { return save_; }
    QListWidget* list() const { return list_; }
    QPushButton* applyButton() const { return apply_; }
    QPushButton* renameButton() const { return rename_; }
    QPushButton* deleteButton() const { return delete_; }
    QPushButton* exportButton() const { return export_; }
    QString message() const;  // the last refusal or confirmation shown under the list
    int currentPose() const;  // -1: none

public slots:
    void saveCurrentPose();     // under the name in nameEdit()
    void applyCurrentPose();
    void renameCurrentPose();   // opens the list's editor on it
    void deleteCurrentPose();

signals:
    void exportRequested();  // the main window asks for the folder

private:
    void rebuild();
    void updateButtons();
    void showMessage(const QString& text, bool problem);
    void onItemEdited(QListWidgetItem* item);

    Document* document_;
    QLineEdit* name_;
    QPushButton* save_;
    QListWidget* list_;
    QPushButton* apply_;
    QPushButton* rename_;
    QPushButton* delete_;
    QPushButton* export_;
    QLabel* message_;
    bool rebuilding_ = false;
    QString select_;  // the pose to make current at the next rebuild
};

}  // namespace studio
