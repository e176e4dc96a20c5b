// mvreid-studio: opens the main window on a dataset (and fusion results files of it), a
// calibration or the built-in demo. With --screenshot it renders the window (or one panel) into
// a PNG and exits.

#include <QApplication>
#include <QCommandLineParser>
#include <QDeadlineTimer>
#include <QIcon>
#include <QImage>
#include <QLibraryInfo>
#include <QLocale>
#include <QSettings>
#include <QTranslator>
#include <QSurfaceFormat>
#include <QThread>
#include <QTimer>
#include <QWindow>

#include <chrono>
#include <memory>
#include <cstdio>

#include "widgets/annotation_session.hpp"
#include "widgets/selftest_edits.hpp"

#include "widgets/frameset_browser.hpp"
#include "widgets/fusion_panel.hpp"
#include "widgets/main_window.hpp"
#include "widgets/matching_panel.hpp"
#include "widgets/scene_view.hpp"

namespace {

std::vector<std::string> splitIds(const QString& list) {
  std::vector<std::string> ids;
  for (const QString& id : list.split(',', Qt::SkipEmptyParts)) {
    ids.push_back(id.trimmed().toStdString());
  }
  return ids;
}

// Lets the window map, lay out and paint a few frames before it is grabbed.
void settle(QWidget& window) {
  QDeadlineTimer deadline(5000);
  while (!deadline.hasExpired() && !(window.windowHandle() && window.windowHandle()->isExposed())) {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
  }
  for (int i = 0; i < 10; ++i) {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    QThread::msleep(10);
  }
}

// The studio's catalogue and Qt's own, for --language, else the "language" setting, else the
// system locale. English needs none.
void installTranslators(QApplication& app, const QString& requested) {
  QString language = requested;
  if (language.isEmpty()) language = QSettings().value("language").toString();
  if (language.isEmpty()) language = QLocale::system().name();
  const QLocale locale(language);
  auto* studio = new QTranslator(&app);
  // English is the fallback: its catalogue only supplies the plural forms.
  if (studio->load(locale, "mvreid", "_", ":/i18n") || studio->load(":/i18n/mvreid_en.qm")) {
    QApplication::installTranslator(studio);
  }
  auto* qt = new QTranslator(&app);
  if (qt->load(locale, "qtbase", "_", QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
    QApplication::installTranslator(qt);
  }
}

// Test only (the studio kill test): places joints through the annotation session one after
// another, autosaving as the user's edits do, and reports each edit and each completed save on
// stdout ("edit n t", "saved n t", t = steady clock in ns), until the process is killed.
int runSelftestEditLoop(mvreid::MainWindow& window, long start, int autosaveMs) {
  mvreid::AnnotationSession* session = window.session();
  if (!window.dataset() || !session->isOpen()) {
    std::fprintf(stderr, "--selftest-edit-loop needs --dataset\n");
    return 2;
  }
  if (autosaveMs > 0) session->setAutosaveDelay(autosaveMs);
  auto now = [] {
    return static_cast<long long>(
        std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch()).count());
  };
  auto edits = std::make_shared<long>(start);
  QObject::connect(session, &mvreid::AnnotationSession::saved, &window, [edits, now](const QString&) {
    std::printf("saved %ld %lld\n", *edits, now());
    std::fflush(stdout);
  });
  auto* timer = new QTimer(&window);
  timer->setInterval(5);
  QObject::connect(timer, &QTimer::timeout, &window, [&window, session, edits, now] {
    const long n = *edits + 1;
    const mvreid::SelftestEdit e = mvreid::selftestEdit(*window.dataset(), n);
    session->setJoint(e.frameset, e.camera, e.person, e.joint, QPointF(e.x, e.y));
    *edits = n;
    std::printf("edit %ld %lld\n", n, now());
    std::fflush(stdout);
  });
  timer->start();
  std::printf("ready %ld %lld\n", start, now());
  std::fflush(stdout);
  return QApplication::exec();
}

}  // namespace

int main(int argc, char** argv) {
  QSurfaceFormat::setDefaultFormat(mvreid::SceneView::defaultFormat());
  QApplication app(argc, argv);
  QApplication::setOrganizationName("mvreid");
  QApplication::setApplicationName("mvreid-studio");
  QApplication::setApplicationVersion(MVREID_VERSION);
  QApplication::setWindowIcon(QIcon(":/mvreid/icons/mvreid-studio.svg"));
  QApplication::setDesktopFileName("mvreid-studio");

  // The language must be known before any translated text is built, so it is read from the
  // arguments ahead of the parser (whose help text is translated too).
  QString language;
  const QStringList args = QApplication::arguments();
  for (int i = 1; i < args.size(); ++i) {
    if (args[i] == QLatin1String("--language") && i + 1 < args.size()) language = args[i + 1];
    if (args[i].startsWith(QLatin1String("--language="))) language = args[i].mid(11);
  }
  installTranslators(app, language);

  QCommandLineParser parser;
  parser.setApplicationDescription(QApplication::translate("main", "mvreid studio: multi-view people re-identification"));
  parser.addHelpOption();
  parser.addVersionOption();
  const QCommandLineOption calibrationOpt("calibration", QApplication::translate("main", "Show the cameras of a calibration file."), "file");
  const QCommandLineOption camerasOpt("cameras", QApplication::translate("main", "Only these camera ids (comma separated)."), "ids");
  const QCommandLineOption datasetOpt("dataset", QApplication::translate("main", "Open a dataset folder."), "folder");
  const QCommandLineOption resultsOpt("results", QApplication::translate("main", "With --dataset: open these fusion results files (mvreid fuse --output); more may follow as arguments."), "file");
  const QCommandLineOption framesetOpt("frameset", QApplication::translate("main", "Show this frame-set index."), "index");
  const QCommandLineOption demoOpt("demo", QApplication::translate("main", "Open the built-in demo folder."), "folder");
  const QCommandLineOption screenshotOpt("screenshot", QApplication::translate("main", "Render into a PNG file and exit."), "png");
  const QCommandLineOption panelOpt("panel", QApplication::translate("main", "With --screenshot: only this panel (%1).").arg(mvreid::MainWindow::panelNames().join(", ")), "name");
  const QCommandLineOption runOpt("run", QApplication::translate("main", "Before --screenshot: run fusion and/or matching (comma separated) on all frame-sets."), "what");
  const QCommandLineOption languageOpt("language", QApplication::translate("main", "User interface language (en, it); default: the system's."), "code");
  const QCommandLineOption sizeOpt("size", QApplication::translate("main", "Window size for --screenshot, WxH."), "WxH", "1280x800");
  parser.addPositionalArgument(QStringLiteral("results"), QApplication::translate("main", "More results files for --results."), QStringLiteral("[file...]"));
  parser.addOptions({calibrationOpt, camerasOpt, datasetOpt, resultsOpt, framesetOpt, demoOpt, screenshotOpt, panelOpt, sizeOpt, languageOpt, runOpt});
  // Test only, hidden from --help: see runSelftestEditLoop.
  QCommandLineOption selftestOpt(QStringLiteral("selftest-edit-loop"), QString(), QStringLiteral("edits-done"));
  selftestOpt.setFlags(QCommandLineOption::HiddenFromHelp);
  QCommandLineOption selftestAutosaveOpt(QStringLiteral("selftest-autosave-ms"), QString(), QStringLiteral("ms"));
  selftestAutosaveOpt.setFlags(QCommandLineOption::HiddenFromHelp);
  parser.addOptions({selftestOpt, selftestAutosaveOpt});
  parser.process(app);

  const bool selftest = parser.isSet(selftestOpt);
  mvreid::MainWindow window(nullptr, !parser.isSet(screenshotOpt) && !selftest);
  QString error;
  bool ok = true;
  if (parser.isSet(datasetOpt)) {
    ok = window.openDataset(parser.value(datasetOpt), &error);
  } else if (parser.isSet(calibrationOpt)) {
    ok = window.openCalibration(parser.value(calibrationOpt), splitIds(parser.value(camerasOpt)), &error);
  } else if (parser.isSet(demoOpt)) {
    ok = window.openDemo(parser.value(demoOpt), &error);
  }
  if (!ok) {
    qCritical("%s", qPrintable(error));
    if (parser.isSet(screenshotOpt)) {
      return 1;
    }
  }

  QStringList results = parser.values(resultsOpt);
  if (!results.isEmpty()) results += parser.positionalArguments();
  else if (!parser.positionalArguments().isEmpty()) {
    qCritical("unexpected arguments %s (results files follow --results)", qPrintable(parser.positionalArguments().join(' ')));
    return 2;
  }
  if (ok && !results.isEmpty() && !window.dataset()) {
    qCritical("--results needs --dataset (the recording the results belong to)");
    return 2;
  }
  for (const QString& file : results) {
    if (!ok) break;
    if (!window.openResults(file, &error)) {
      qCritical("%s", qPrintable(error));
      if (parser.isSet(screenshotOpt)) return 1;
    }
  }

  if (ok && parser.isSet(framesetOpt)) {
    bool isInt = false;
    const int index = parser.value(framesetOpt).toInt(&isInt);
    if (!isInt || !window.dataset() || !window.dataset()->findFrameSet(index)) {
      qCritical("no frame-set %s in the dataset", qPrintable(parser.value(framesetOpt)));
      if (parser.isSet(screenshotOpt)) return 1;
    } else {
      window.setCurrentFrameSet(index);
    }
  }
  if (selftest) {
    if (!ok) return 1;
    return runSelftestEditLoop(window, parser.value(selftestOpt).toLong(), parser.value(selftestAutosaveOpt).toInt());
  }
  const QString panel = parser.value(panelOpt);
  if (!panel.isEmpty() && !mvreid::MainWindow::panelNames().contains(panel)) {
    qCritical("unknown panel %s (known: %s)", qPrintable(panel), qPrintable(mvreid::MainWindow::panelNames().join(", ")));
    return 2;
  }

  if (parser.isSet(screenshotOpt)) {
    const QStringList wh = parser.value(sizeOpt).split('x');
    if (wh.size() == 2) {
      window.resize(wh[0].toInt(), wh[1].toInt());
    }
    window.show();
    if (!panel.isEmpty()) window.showPanel(panel, true);
    settle(window);
    for (const QString& what : parser.value(runOpt).split(',', Qt::SkipEmptyParts)) {
      if (!window.dataset()) break;
      window.browser()->selectFrameSets(frameSetIndices(*window.dataset()));
      if (what == QLatin1String("fusion")) {
        window.fusionPanel()->start();
        window.fusionPanel()->waitForRun();
      } else if (what == QLatin1String("matching")) {
        window.matchingPanel()->start();
        window.matchingPanel()->waitForRun();
      } else {
        qCritical("unknown --run %s (fusion, matching)", qPrintable(what));
        return 2;
      }
    }
    window.waitForImages();
    settle(window);
    const QImage image = window.screenshot(panel);
    if (image.isNull() || !image.save(parser.value(screenshotOpt), "PNG")) {
      qCritical("cannot write screenshot %s", qPrintable(parser.value(screenshotOpt)));
      return 1;
    }
    return 0;
  }
  window.show();
  return QApplication::exec();
}
