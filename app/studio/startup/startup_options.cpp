#include "startup/startup_options.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QGuiApplication>

namespace studio {

bool parseStartupOptions(const QStringList& arguments, StartupOptions& options, QString& message, int& exitCode) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        QCoreApplication::translate("main", "SparseDG Studio: sparse localized decomposition of mesh animations"));
    const QCommandLineOption help = parser.addHelpOption();
    const QCommandLineOption version = parser.addVersionOption();
    parser.addPositionalArgument(QStringLiteral("path"),
                                 QCoreApplication::translate("main", "A folder of frames or a result file (.h5) to open"),
                                 QStringLiteral("[FOLDER|RESULT.h5]"));
    const QCommandLineOption noExample(QStringLiteral("no-example"),
                                       QCoreApplication::translate("main", "Start without opening the bundled example"));
    const QCommandLineOption screenshots(QStringLiteral("screenshot-dir"),
                                         QCoreApplication::translate("main", "Write a screenshot per view mode to DIR and quit"),
                                         QStringLiteral("DIR"));
    const QCommandLineOption benchmark(QStringLiteral("benchmark-slider"),
                                       QCoreApplication::translate("main", "Measure the weight-slider update rate on FOLDER and quit"),
                                       QStringLiteral("FOLDER"));
    const QCommandLineOption components(QStringLiteral("components"),
                                        QCoreApplication::translate("main", "K for --screenshot-dir/--benchmark-slider (default 8)"),
                                        QStringLiteral("K"), QStringLiteral("8"));
    const QCommandLineOption iterations(QStringLiteral("iterations"),
                                        QCoreApplication::translate("main", "Iterations for --screenshot-dir/--benchmark-slider (default 5)"),
                                        QStringLiteral("N"), QStringLiteral("5"));
    const QCommandLineOption steps(QStringLiteral("steps"),
                                   QCoreApplication::translate("main", "Slider positions for --benchmark-slider (default 300)"),
                                   QStringLiteral("N"), QStringLiteral("300"));
    const QCommandLineOption method(QStringLiteral("method"),
                                    QCoreApplication::translate("main", "dg or vertex for --screenshot-dir/--benchmark-slider"),
                                    QStringLiteral("METHOD"), QStringLiteral("dg"));
    const QCommandLineOption noRestore(QStringLiteral("no-restore"),
                                       QCoreApplication::translate("main", "Do not offer to restore a session left by a crash (scripted runs)"));
    const QCommandLineOption restore(QStringLiteral("restore"),
                                     QCoreApplication::translate("main", "Restore a session left by a crash without asking (tests, scripting)"));
    const QCommandLineOption setWeights(QStringLiteral("set-weights"),
                                        QCoreApplication::translate("main", "Set edited weights once the result is open, e.g. 0=0.8,3=-0.5 (tests, scripting)"),
                                        QStringLiteral("LIST"));
    parser.addOptions({noExample, screenshots, benchmark, components, iterations, steps, method, noRestore, restore, setWeights});

    exitCode = 0;
    if (!parser.parse(arguments)) {
        message = parser.errorText() + QLatin1Char('\n') + parser.helpText();
        exitCode = 2;
        return false;
    }
    if (parser.isSet(help)) {
        message = parser.helpText();
        return false;
    }
    if (parser.isSet(version)) {
        message = QCoreApplication::applicationName() + QLatin1Char(' ') + QCoreApplication::applicationVersion();
        return false;
    }
    const QStringList positional = parser.positionalArguments();
    if (positional.size() > 1) {
        message = QCoreApplication::translate("main", "expected at most one folder or result file\n") + parser.helpText();
        exitCode = 2;
        return false;
    }
    options.open = positional.value(0);
    options.noExample = parser.isSet(noExample);
    options.screenshotDir = parser.value(screenshots);
    options.benchmarkFolder = parser.value(benchmark);
    bool ok1 = false, ok2 = false, ok3 = false;
    options.components = parser.value(components).toInt(&ok1);
    options.iterations = parser.value(iterations).toInt(&ok2);
    options.benchmarkSteps = parser.value(steps).toInt(&ok3);
    options.method = parser.value(method);
    if (!ok1 || !ok2 || !ok3 || options.components < 1 || options.iterations < 1 || options.benchmarkSteps < 1 ||
        (options.method != QLatin1String("dg") && options.method != QLatin1String("vertex"))) {
        message = QCoreApplication::translate("main", "--components, --iterations and --steps need positive integers, --method dg or vertex");
        exitCode = 2;
        return false;
    }
    if (parser.isSet(noRestore) && parser.isSet(restore)) {
        message = QCoreApplication::translate("main", "--restore and --no-restore exclude each other");
        exitCode = 2;
        return false;
    }
    options.restore = parser.isSet(noRestore) ? StartupOptions::Restore::Skip
                      : parser.isSet(restore) ? StartupOptions::Restore::Accept
                                              : StartupOptions::Restore::Ask;
    for (const QString& item : parser.value(setWeights).split(QLatin1Char(','), Qt::SkipEmptyParts)) {
        const qsizetype eq = item.indexOf(QLatin1Char('='));
        bool okK = false, okW = false;
        const int k = eq > 0 ? item.left(eq).toInt(&okK) : -1;
        const double w = eq > 0 ? item.mid(eq + 1).toDouble(&okW) : 0.0;
        if (!okK || !okW || k < 0) {
            message = QCoreApplication::translate("main", "--set-weights expects K=W pairs (0-based K), got '%1'").arg(item);
            exitCode = 2;
            return false;
        }
        options.setWeights.append({k, w});
    }
    return true;
}

}  // namespace studio

namespace studio {

void setApplicationIdentity() {
    QCoreApplication::setOrganizationName(QStringLiteral("SparseDG"));
    QCoreApplication::setOrganizationDomain(QStringLiteral("sparsedg.github.io"));
    QCoreApplication::setApplicationName(QStringLiteral("SparseDG Studio"));
    QCoreApplication::setApplicationVersion(QStringLiteral(SPARSEDG_VERSION));
    QGuiApplication::setDesktopFileName(QStringLiteral("io.github.sparsedg.Studio"));
}

}  // namespace studio
