#include "docks/settings_dock.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QSettings>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QThread>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <map>

#include "docks/wheel_guard.h"
#include "jobs/job_progress_widget.h"
#include "sparsedg/core/errors.h"
#include "sparsedg/decompose/settings_schema.h"

namespace studio {

namespace {

QString key(const sdg::Setting& setting) { return QStringLiteral("decomposition/") + QString::fromLatin1(setting.id); }

// The table's help, as a sentence.
QString tooltip(const sdg::Setting& setting) {
    QString text = QString::fromUtf8(setting.help);
    if (!text.isEmpty()) text[0] = text[0].toUpper();
    return text + QLatin1Char('.');
}

}  // namespace

SettingsDock::SettingsDock(QWidget* parent) : QDockWidget(tr("Decomposition"), parent) {
    setObjectName(QStringLiteral("settingsDock"));
    auto* body = new QWidget(this);
    auto* layout = new QVBoxLayout(body);

    // One form per group, in the table's order: the main one bare, the others in group boxes.
    std::map<sdg::SettingGroup, QFormLayout*> forms;
    auto formOf = [&](sdg::SettingGroup group) -> QFormLayout* {
        if (auto it = forms.find(group); it != forms.end()) return it->second;
        QFormLayout* form = nullptr;
        if (group == sdg::SettingGroup::Main) {
            form = new QFormLayout;
            layout->addLayout(form);
        } else {
            auto* box = new QGroupBox(QString::fromUtf8(sdg::groupTitle(group)), body);
            form = new QFormLayout(box);
            layout->addWidget(box);
        }
        return forms[group] = form;
    };
    for (sdg::SettingGroup group :
         {sdg::SettingGroup::Main, sdg::SettingGroup::BeyondThePaper, sdg::SettingGroup::SolverDetails}) {
        for (const sdg::Setting& setting : sdg::settingsSchema()) {
            if (!setting.inStudio || setting.group != group) continue;
            QFormLayout* form = formOf(group);
            QWidget* widget = createWidget(setting, form->parentWidget() ? form->parentWidget() : body);
            if (setting.type == sdg::SettingType::Boolean) form->addRow(QString(), widget);
            else form->addRow(QString::fromUtf8(setting.label), widget);
            fields_.push_back({&setting, widget});
        }
        if (group == sdg::SettingGroup::BeyondThePaper) {
            QFormLayout* form = formOf(group);
            paperMode_ = new QPushButton(tr("Paper's settings"), form->parentWidget());
            paperMode_->setObjectName(QStringLiteral("paperModeButton"));
            paperMode_->setToolTip(tr("The paper's exact behaviour: every setting above as in the paper, 10 iterations, no tolerance"));
            form->addRow(QString(), paperMode_);
        }
    }

    layout->addStretch(1);
    // The settings scroll, so that the dock never forces the window taller than the screen
    // allows; the Decompose button, the progress and the status stay below them, always visible.
    auto* scroll = new QScrollArea;
    scroll->setObjectName(QStringLiteral("settingsScrollArea"));
    scroll->setWidget(body);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    WheelGuard::install(body);

    auto* dockBody = new QWidget(this);
    decompose_ = new QPushButton(tr("Decompose"), dockBody);
    decompose_->setObjectName(QStringLiteral("decomposeButton"));
    decompose_->setToolTip(tr("Decompose the open sequence with these settings (Ctrl+Return)"));
    decompose_->setDefault(true);
    status_ = new QLabel(tr("No sequence open"), dockBody);
    status_->setObjectName(QStringLiteral("resultStatus"));
    status_->setWordWrap(true);
    progress_ = new JobProgressWidget(dockBody);
    auto* dockLayout = new QVBoxLayout(dockBody);
    dockLayout->setContentsMargins(0, 0, 0, 4);
    dockLayout->addWidget(scroll, 1);
    auto* runLayout = new QVBoxLayout;
    runLayout->setContentsMargins(9, 0, 9, 0);
    runLayout->addWidget(decompose_);
    runLayout->addWidget(progress_);
    runLayout->addWidget(status_);
    dockLayout->addLayout(runLayout);
    setWidget(dockBody);

    // A lambda chosen by validation ignores the one given: its box is greyed out meanwhile.
    connect(this, &SettingsDock::settingsChanged, this, &SettingsDock::updateDependentWidgets);
    setSettings(sdg::DecompositionSettings());
    connect(paperMode_, &QPushButton::clicked, this, [this] {
        sdg::DecompositionSettings s = settings();
        s.setPaperMode();
        setSettings(s);
    });
    connect(decompose_, &QPushButton::clicked, this, &SettingsDock::decomposeRequested);
}

QWidget* SettingsDock::createWidget(const sdg::Setting& setting, QWidget* parent) {
    QWidget* widget = nullptr;
    // Unbounded ranges end at the table's studio maximum.
    const double maximum = setting.guiMaximum > 0 ? std::min(setting.maximum, setting.guiMaximum) : setting.maximum;
    switch (setting.type) {
        case sdg::SettingType::Integer: {
            auto* box = new QSpinBox(parent);
            box->setRange(static_cast<int>(setting.minimum) + (setting.minimumExclusive ? 1 : 0), static_cast<int>(maximum));
            box->setSingleStep(std::max(1, static_cast<int>(setting.step)));
            if (setting.specialValueText)
                box->setSpecialValueText(
                    QStringLiteral("%1 (%2)").arg(QString::fromUtf8(setting.specialValueText)).arg(QThread::idealThreadCount()));
            connect(box, &QSpinBox::valueChanged, this, &SettingsDock::settingsChanged);
            widget = box;
            break;
        }
        case sdg::SettingType::Real: {
            auto* box = new QDoubleSpinBox(parent);
            box->setDecimals(setting.decimals);
            const double resolution = std::pow(10.0, -setting.decimals);
            box->setRange(setting.minimum + (setting.minimumExclusive ? resolution : 0.0), maximum);
            box->setSingleStep(setting.step);
            if (setting.suffix) box->setSuffix(QString::fromUtf8(setting.suffix));
            connect(box, &QDoubleSpinBox::valueChanged, this, &SettingsDock::settingsChanged);
            widget = box;
            break;
        }
        case sdg::SettingType::Boolean: {
            auto* box = new QCheckBox(QString::fromUtf8(setting.label), parent);
            connect(box, &QCheckBox::toggled, this, &SettingsDock::settingsChanged);
            widget = box;
            break;
        }
        case sdg::SettingType::Choice: {
            // Item data: the value's name, as the table stores it.
            auto* box = new QComboBox(parent);
            for (const sdg::ChoiceName& choice : *setting.choices)
                if (choice.label) box->addItem(QString::fromUtf8(choice.label), QString::fromLatin1(choice.name));
            connect(box, &QComboBox::currentIndexChanged, this, &SettingsDock::settingsChanged);
            widget = box;
            break;
        }
    }
    widget->setObjectName(QString::fromLatin1(setting.id) + QStringLiteral("Box"));
    widget->setToolTip(tooltip(setting));
    return widget;
}

void SettingsDock::readWidget(const Field& field, sdg::DecompositionSettings& s) const {
    const sdg::Setting& setting = *field.setting;
    if (auto* box = qobject_cast<QSpinBox*>(field.widget)) setting.setValue(s, box->value());
    else if (auto* box = qobject_cast<QDoubleSpinBox*>(field.widget)) setting.setValue(s, box->value());
    else if (auto* box = qobject_cast<QCheckBox*>(field.widget)) setting.setValue(s, box->isChecked() ? 1 : 0);
    else if (auto* box = qobject_cast<QComboBox*>(field.widget)) setting.set(s, box->currentData().toString().toStdString());
}

void SettingsDock::showValue(const Field& field, const sdg::DecompositionSettings& s) {
    const sdg::Setting& setting = *field.setting;
    const QSignalBlocker blocker(field.widget);
    if (auto* box = qobject_cast<QSpinBox*>(field.widget)) box->setValue(static_cast<int>(setting.value(s)));
    else if (auto* box = qobject_cast<QDoubleSpinBox*>(field.widget)) box->setValue(setting.value(s));
    else if (auto* box = qobject_cast<QCheckBox*>(field.widget)) box->setChecked(setting.value(s) != 0);
    else if (auto* box = qobject_cast<QComboBox*>(field.widget))
        box->setCurrentIndex(box->findData(QString::fromStdString(setting.get(s))));
}

sdg::DecompositionSettings SettingsDock::settings() const {
    sdg::DecompositionSettings s = hidden_;
    for (const Field& field : fields_) readWidget(field, s);
    return s;
}

void SettingsDock::setSettings(const sdg::DecompositionSettings& s) {
    hidden_ = s;
    for (const Field& field : fields_) showValue(field, s);
    emit settingsChanged();
}

void SettingsDock::restore(const QSettings& store) {
    sdg::DecompositionSettings s = settings();
    for (const Field& field : fields_) {
        const QString name = key(*field.setting);
        if (!store.contains(name)) continue;
        try {
            field.setting->set(s, store.value(name).toString().toStdString(), name.toStdString());
        } catch (const sdg::ParameterError&) {
            // A settings file from another version: keep this setting's current value.
        }
    }
    setSettings(s);
}

void SettingsDock::save(QSettings& store) const {
    const sdg::DecompositionSettings s = settings();
    for (const Field& field : fields_) store.setValue(key(*field.setting), QString::fromStdString(field.setting->get(s)));
}

QComboBox* SettingsDock::methodBox() const { return findChild<QComboBox*>(QStringLiteral("methodBox")); }
QSpinBox* SettingsDock::componentsBox() const { return findChild<QSpinBox*>(QStringLiteral("componentsBox")); }
QSpinBox* SettingsDock::iterationsBox() const { return findChild<QSpinBox*>(QStringLiteral("iterationsBox")); }

void SettingsDock::updateDependentWidgets() {
    const bool lambdaGiven = settings().lambdaChoice == sdg::LambdaChoice::Fixed;
    for (const Field& field : fields_)
        if (std::string(field.setting->id) == "lambda") field.widget->setEnabled(lambdaGiven);
}

void SettingsDock::setDecomposeEnabled(bool enabled) { decompose_->setEnabled(enabled); }

void SettingsDock::setStatus(const QString& text, bool warning) {
    status_->setText(text);
    status_->setStyleSheet(warning ? QStringLiteral("color: #a05a00; font-weight: bold;") : QString());
}

QString SettingsDock::status() const { return status_->text(); }

}  // namespace studio
