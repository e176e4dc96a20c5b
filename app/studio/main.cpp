// mvreid-studio: opens the main window on a dataset, a calibration or the built-in demo.
// With --screenshot it renders the window (or one panel) into a PNG and exits.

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
#include <QWindow>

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
  const QCommandLineOption framesetOpt("frameset", QApplication::translate("main", "Show this frame-set index."), "index");
  const QCommandLineOption demoOpt("demo", QApplication::translate("main", "Open the built-in demo folder."), "folder");
  const QCommandLineOption screenshotOpt("screenshot", QApplication::translate("main", "Render into a PNG file and exit."), "png");
  const QCommandLineOption panelOpt("panel", QApplication::translate("main", "With --screenshot: only this panel (%1).").arg(mvreid::MainWindow::panelNames().join(", ")), "name");
  const QCommandLineOption runOpt("run", QApplication::translate("main", "Before --screenshot: run fusion and/or matching (comma separated) on all frame-sets."), "what");
  const QCommandLineOption languageOpt("language", QApplication::translate("main", "User interface language (en, it); default: the system's."), "code");
  const QCommandLineOption sizeOpt("size", QApplication::translate("main", "Window size for --screenshot, WxH."), "WxH", "1280x800");
  parser.addOptions({calibrationOpt, camerasOpt, datasetOpt, framesetOpt, demoOpt, screenshotOpt, panelOpt, sizeOpt, languageOpt, runOpt});
  parser.process(app);

  mvreid::MainWindow window(nullptr, !parser.isSet(screenshotOpt));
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
    if (!panel.isEmpty()) window.showPanel(panel);
    settle(window);
    for (const QString& what : parser.value(runOpt).split(',', Qt::SkipEmptyParts)) {
      if (!window.dataset()) break;
      std::vector<int> all;
      for (const auto& fs : window.dataset()->framesets) all.push_back(fs.index);
      window.browser()->selectFrameSets(all);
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
