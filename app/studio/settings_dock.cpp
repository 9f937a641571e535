#include "settings_dock.h"

#include <QCheckBox>
#include <algorithm>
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

#include "job_progress_widget.h"
#include "sparsedg/core/errors.h"

namespace studio {

SettingsDock::SettingsDock(QWidget* parent) : QDockWidget(tr("Decomposition"), parent) {
    setObjectName(QStringLiteral("settingsDock"));
    auto* body = new QWidget(this);
    auto* form = new QFormLayout;

    method_ = new QComboBox(body);
    method_->setObjectName(QStringLiteral("methodBox"));
    method_->addItem(tr("Deformation gradients"), static_cast<int>(sdg::Method::DeformationGradient));
    method_->addItem(tr("Vertex SPLOCS"), static_cast<int>(sdg::Method::Vertex));
    method_->setToolTip(tr("Deformation gradients: Huang et al. 2014 (per triangle). Vertex SPLOCS: Neumann et al. 2013 (per vertex)."));
    form->addRow(tr("Method"), method_);

    const sdg::DecompositionSettings defaults;
    components_ = new QSpinBox(body);
    components_->setObjectName(QStringLiteral("componentsBox"));
    components_->setRange(1, 1000);
    components_->setValue(defaults.solver.components);
    components_->setToolTip(tr("K, the number of components"));
    form->addRow(tr("Components K"), components_);

    const QString distanceUnit =
        tr("Geodesic distance in normalised units: the longest side of the animation's bounding box is 1.");
    dMin_ = new QDoubleSpinBox(body);
    dMin_->setObjectName(QStringLiteral("dMinBox"));
    dMin_->setRange(0.0, 100.0);
    dMin_->setDecimals(3);
    dMin_->setSingleStep(0.05);
    dMin_->setValue(defaults.solver.dMin);
    dMin_->setSuffix(tr(" × box"));
    dMin_->setToolTip(tr("d_min: support radius below which there is no penalty. ") + distanceUnit);
    form->addRow(tr("d_min"), dMin_);

    dMax_ = new QDoubleSpinBox(body);
    dMax_->setObjectName(QStringLiteral("dMaxBox"));
    dMax_->setRange(0.0, 100.0);
    dMax_->setDecimals(3);
    dMax_->setSingleStep(0.05);
    dMax_->setValue(defaults.solver.dMax);
    dMax_->setSuffix(tr(" × box"));
    dMax_->setToolTip(tr("d_max: support radius beyond which the penalty is full. ") + distanceUnit);
    form->addRow(tr("d_max"), dMax_);

    lambda_ = new QDoubleSpinBox(body);
    lambda_->setObjectName(QStringLiteral("lambdaBox"));
    lambda_->setRange(0.0, 1000.0);
    lambda_->setDecimals(3);
    lambda_->setValue(defaults.solver.lambda);
    lambda_->setToolTip(tr("Sparsity weight lambda, in the data scaled by 1/std(X)"));
    form->addRow(tr("lambda"), lambda_);

    iterations_ = new QSpinBox(body);
    iterations_->setObjectName(QStringLiteral("iterationsBox"));
    iterations_->setRange(1, 10000);
    iterations_->setValue(defaults.solver.iterations);
    iterations_->setToolTip(tr("Outer iterations of the solver"));
    form->addRow(tr("Iterations"), iterations_);

    align_ = new QCheckBox(tr("Rigid alignment onto frame 0"), body);
    align_->setObjectName(QStringLiteral("alignBox"));
    align_->setChecked(defaults.align);
    form->addRow(QString(), align_);

    threads_ = new QSpinBox(body);
    threads_->setObjectName(QStringLiteral("threadsBox"));
    threads_->setRange(0, 256);
    threads_->setSpecialValueText(tr("All cores (%1)").arg(QThread::idealThreadCount()));
    threads_->setValue(defaults.threads);
    threads_->setToolTip(tr("Threads of the decomposition; fewer leave cores for other work. The result does not depend on it."));
    form->addRow(tr("Threads"), threads_);

    // Beyond the paper: each option's item data is the enum value it stands for.
    auto* advanced = new QGroupBox(tr("Beyond the paper"), body);
    auto* advancedForm = new QFormLayout(advanced);
    auto toggleBox = [&](const char* name, const QString& tip) {
        auto* box = new QComboBox(advanced);
        box->setObjectName(QString::fromLatin1(name));
        box->addItem(tr("Auto"), static_cast<int>(sdg::Toggle::Auto));
        box->addItem(tr("On"), static_cast<int>(sdg::Toggle::On));
        box->addItem(tr("Off"), static_cast<int>(sdg::Toggle::Off));
        box->setToolTip(tip);
        return box;
    };
    globalMotion_ = toggleBox("globalMotionBox",
                              tr("Remove each frame's rigid motion before the features, keep it and re-apply it to "
                                 "frames. Auto: on for deformation gradients when a frame moves rigidly by more than 5 "
                                 "degrees or 5% of the diagonal. Takes precedence over rigid alignment."));
    advancedForm->addRow(tr("Global motion"), globalMotion_);
    rotationLifting_ = toggleBox("rotationLiftingBox",
                                 tr("Consistent rotation vectors for limbs that turn past half a turn. Auto: when a "
                                    "rotation exceeds 0.9 pi."));
    advancedForm->addRow(tr("Rotations past 180°"), rotationLifting_);
    stretch_ = new QComboBox(advanced);
    stretch_->setObjectName(QStringLiteral("stretchBox"));
    stretch_->addItem(tr("log P"), static_cast<int>(sdg::StretchRepresentation::Log));
    stretch_->addItem(tr("P − I (paper)"), static_cast<int>(sdg::StretchRepresentation::Linear));
    stretch_->setToolTip(tr("Stretch features: log P keeps a few extremely stretched triangles from dominating"));
    advancedForm->addRow(tr("Stretch"), stretch_);
    lambdaScaling_ = new QComboBox(advanced);
    lambdaScaling_->setObjectName(QStringLiteral("lambdaScalingBox"));
    lambdaScaling_->addItem(tr("lambda · b/3"), static_cast<int>(sdg::LambdaScaling::Linear));
    lambdaScaling_->addItem(tr("lambda · √(b/3)"), static_cast<int>(sdg::LambdaScaling::Sqrt));
    lambdaScaling_->addItem(tr("lambda (paper)"), static_cast<int>(sdg::LambdaScaling::None));
    lambdaScaling_->setToolTip(tr("Sparsity weight per block of b numbers (b = 9 for gradients, 3 for vertices)"));
    advancedForm->addRow(tr("Sparsity per block"), lambdaScaling_);
    tolerance_ = new QDoubleSpinBox(advanced);
    tolerance_->setObjectName(QStringLiteral("toleranceBox"));
    tolerance_->setRange(0.0, 0.5);
    tolerance_->setDecimals(5);
    tolerance_->setSingleStep(0.0005);
    tolerance_->setToolTip(tr("Stop when the objective falls by less than this share per iteration (0: run all iterations)"));
    advancedForm->addRow(tr("Tolerance"), tolerance_);
    paperMode_ = new QPushButton(tr("Paper's settings"), advanced);
    paperMode_->setObjectName(QStringLiteral("paperModeButton"));
    paperMode_->setToolTip(tr("The paper's exact behaviour: all of the above off, 10 iterations, no tolerance"));
    advancedForm->addRow(QString(), paperMode_);
    globalMotion_->setCurrentIndex(globalMotion_->findData(static_cast<int>(defaults.globalMotion)));
    rotationLifting_->setCurrentIndex(rotationLifting_->findData(static_cast<int>(defaults.rotationLifting)));
    stretch_->setCurrentIndex(stretch_->findData(static_cast<int>(defaults.stretch)));
    lambdaScaling_->setCurrentIndex(lambdaScaling_->findData(static_cast<int>(defaults.lambdaScaling)));
    tolerance_->setValue(defaults.solver.tolerance);

    decompose_ = new QPushButton(tr("Decompose"), body);
    decompose_->setObjectName(QStringLiteral("decomposeButton"));
    decompose_->setDefault(true);
    status_ = new QLabel(tr("No sequence open"), body);
    status_->setObjectName(QStringLiteral("resultStatus"));
    status_->setWordWrap(true);
    progress_ = new JobProgressWidget(body);

    auto* layout = new QVBoxLayout(body);
    layout->addLayout(form);
    layout->addWidget(advanced);
    layout->addWidget(decompose_);
    layout->addWidget(progress_);
    layout->addWidget(status_);
    layout->addStretch(1);
    // Scrollable, so that the dock never forces the window taller than the screen allows.
    auto* scroll = new QScrollArea(this);
    scroll->setWidget(body);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    setWidget(scroll);

    connect(method_, &QComboBox::currentIndexChanged, this, &SettingsDock::settingsChanged);
    connect(components_, &QSpinBox::valueChanged, this, &SettingsDock::settingsChanged);
    connect(dMin_, &QDoubleSpinBox::valueChanged, this, &SettingsDock::settingsChanged);
    connect(dMax_, &QDoubleSpinBox::valueChanged, this, &SettingsDock::settingsChanged);
    connect(lambda_, &QDoubleSpinBox::valueChanged, this, &SettingsDock::settingsChanged);
    connect(iterations_, &QSpinBox::valueChanged, this, &SettingsDock::settingsChanged);
    connect(align_, &QCheckBox::toggled, this, &SettingsDock::settingsChanged);
    for (QComboBox* box : {globalMotion_, rotationLifting_, stretch_, lambdaScaling_})
        connect(box, &QComboBox::currentIndexChanged, this, &SettingsDock::settingsChanged);
    connect(tolerance_, &QDoubleSpinBox::valueChanged, this, &SettingsDock::settingsChanged);
    connect(threads_, &QSpinBox::valueChanged, this, &SettingsDock::settingsChanged);
    connect(paperMode_, &QPushButton::clicked, this, [this] {
        sdg::DecompositionSettings s = settings();
        s.setPaperMode();
        setSettings(s);
    });
    connect(decompose_, &QPushButton::clicked, this, &SettingsDock::decomposeRequested);
}

sdg::DecompositionSettings SettingsDock::settings() const {
    sdg::DecompositionSettings s = hidden_;
    s.method = static_cast<sdg::Method>(method_->currentData().toInt());
    s.solver.components = components_->value();
    s.solver.dMin = dMin_->value();
    s.solver.dMax = dMax_->value();
    s.solver.lambda = lambda_->value();
    s.solver.iterations = iterations_->value();
    s.align = align_->isChecked();
    s.globalMotion = static_cast<sdg::Toggle>(globalMotion_->currentData().toInt());
    s.rotationLifting = static_cast<sdg::Toggle>(rotationLifting_->currentData().toInt());
    s.stretch = static_cast<sdg::StretchRepresentation>(stretch_->currentData().toInt());
    s.lambdaScaling = static_cast<sdg::LambdaScaling>(lambdaScaling_->currentData().toInt());
    s.solver.tolerance = tolerance_->value();
    s.threads = threads_->value();
    return s;
}

void SettingsDock::setSettings(const sdg::DecompositionSettings& s) {
    hidden_ = s;
    {
        const QSignalBlocker b1(method_), b2(components_), b3(dMin_), b4(dMax_), b5(lambda_), b6(iterations_), b7(align_),
            b8(globalMotion_), b9(rotationLifting_), b10(stretch_), b11(lambdaScaling_), b12(tolerance_), b13(threads_);
        method_->setCurrentIndex(method_->findData(static_cast<int>(s.method)));
        components_->setValue(s.solver.components);
        dMin_->setValue(s.solver.dMin);
        dMax_->setValue(s.solver.dMax);
        lambda_->setValue(s.solver.lambda);
        iterations_->setValue(s.solver.iterations);
        align_->setChecked(s.align);
        globalMotion_->setCurrentIndex(globalMotion_->findData(static_cast<int>(s.globalMotion)));
        rotationLifting_->setCurrentIndex(rotationLifting_->findData(static_cast<int>(s.rotationLifting)));
        stretch_->setCurrentIndex(stretch_->findData(static_cast<int>(s.stretch)));
        lambdaScaling_->setCurrentIndex(lambdaScaling_->findData(static_cast<int>(s.lambdaScaling)));
        tolerance_->setValue(s.solver.tolerance);
        threads_->setValue(s.threads);
    }
    emit settingsChanged();
}

void SettingsDock::restore(const QSettings& store) {
    sdg::DecompositionSettings s = settings();
    s.method = store.value(QStringLiteral("decomposition/method"), QStringLiteral("dg")).toString() == QLatin1String("vertex")
                   ? sdg::Method::Vertex
                   : sdg::Method::DeformationGradient;
    s.solver.components = store.value(QStringLiteral("decomposition/components"), s.solver.components).toInt();
    s.solver.dMin = store.value(QStringLiteral("decomposition/dMin"), s.solver.dMin).toDouble();
    s.solver.dMax = store.value(QStringLiteral("decomposition/dMax"), s.solver.dMax).toDouble();
    s.solver.lambda = store.value(QStringLiteral("decomposition/lambda"), s.solver.lambda).toDouble();
    s.solver.iterations = store.value(QStringLiteral("decomposition/iterations"), s.solver.iterations).toInt();
    s.align = store.value(QStringLiteral("decomposition/align"), s.align).toBool();
    // Enums are stored by their CLI names, so that a changed enum order cannot misread them.
    const auto text = [&](const char* key, const char* fallback) {
        return store.value(QString::fromLatin1(key), QString::fromLatin1(fallback)).toString().toStdString();
    };
    try {
        s.globalMotion = sdg::parseToggle(text("decomposition/globalMotion", sdg::toggleName(s.globalMotion)), "");
        s.rotationLifting = sdg::parseToggle(text("decomposition/rotationLifting", sdg::toggleName(s.rotationLifting)), "");
        s.lambdaScaling = sdg::parseLambdaScaling(text("decomposition/lambdaScaling", sdg::lambdaScalingName(s.lambdaScaling)));
    } catch (const sdg::ParameterError&) {
        // A settings file from another version: keep the defaults.
    }
    s.stretch = text("decomposition/stretch", s.stretch == sdg::StretchRepresentation::Log ? "log" : "linear") == "linear"
                    ? sdg::StretchRepresentation::Linear
                    : sdg::StretchRepresentation::Log;
    s.solver.tolerance = store.value(QStringLiteral("decomposition/tolerance"), s.solver.tolerance).toDouble();
    s.threads = std::max(0, store.value(QStringLiteral("decomposition/threads"), s.threads).toInt());
    setSettings(s);
}

void SettingsDock::save(QSettings& store) const {
    const sdg::DecompositionSettings s = settings();
    store.setValue(QStringLiteral("decomposition/method"), QString::fromUtf8(sdg::methodName(s.method)));
    store.setValue(QStringLiteral("decomposition/components"), s.solver.components);
    store.setValue(QStringLiteral("decomposition/dMin"), s.solver.dMin);
    store.setValue(QStringLiteral("decomposition/dMax"), s.solver.dMax);
    store.setValue(QStringLiteral("decomposition/lambda"), s.solver.lambda);
    store.setValue(QStringLiteral("decomposition/iterations"), s.solver.iterations);
    store.setValue(QStringLiteral("decomposition/align"), s.align);
    store.setValue(QStringLiteral("decomposition/globalMotion"), QString::fromLatin1(sdg::toggleName(s.globalMotion)));
    store.setValue(QStringLiteral("decomposition/rotationLifting"), QString::fromLatin1(sdg::toggleName(s.rotationLifting)));
    store.setValue(QStringLiteral("decomposition/stretch"),
                   s.stretch == sdg::StretchRepresentation::Log ? QStringLiteral("log") : QStringLiteral("linear"));
    store.setValue(QStringLiteral("decomposition/lambdaScaling"), QString::fromLatin1(sdg::lambdaScalingName(s.lambdaScaling)));
    store.setValue(QStringLiteral("decomposition/tolerance"), s.solver.tolerance);
    store.setValue(QStringLiteral("decomposition/threads"), s.threads);
}

void SettingsDock::setDecomposeEnabled(bool enabled) { decompose_->setEnabled(enabled); }

void SettingsDock::setStatus(const QString& text, bool warning) {
    status_->setText(text);
    status_->setStyleSheet(warning ? QStringLiteral("color: #a05a00; font-weight: bold;") : QString());
}

QString SettingsDock::status() const { return status_->text(); }

}  // namespace studio
