// Translations: the Italian catalogue translates every user-visible string of the studio's
// sources (lupdate run afresh must find nothing new), and loading it turns the window Italian.

#include <set>

#include <QFile>
#include <QLibraryInfo>
#include <QTableWidget>
#include <QMenuBar>
#include <QProcess>
#include <QTemporaryDir>
#include <QTranslator>
#include <QXmlStreamReader>
#include <QtTest>

#include "widget_test_support.hpp"
#include "widgets/main_window.hpp"

using namespace mvreid;

namespace {

struct Catalogue {
  std::set<QString> sources;
  std::set<QString> untranslated;
};

Catalogue readTs(const QString& path) {
  Catalogue c;
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return c;
  QXmlStreamReader xml(&f);
  QString source, translation;
  bool numerus = false, unfinished = false;
  int forms = 0;
  while (!xml.atEnd()) {
    xml.readNext();
    if (xml.isStartElement()) {
      if (xml.name() == QLatin1String("message")) {
        numerus = xml.attributes().value("numerus") == QLatin1String("yes");
        source.clear();
        translation.clear();
        forms = 0;
        unfinished = false;
      } else if (xml.name() == QLatin1String("source")) {
        source = xml.readElementText();
      } else if (xml.name() == QLatin1String("translation")) {
        unfinished = xml.attributes().value("type") == QLatin1String("unfinished");
        if (!numerus) translation = xml.readElementText();
      } else if (xml.name() == QLatin1String("numerusform")) {
        if (!xml.readElementText().trimmed().isEmpty()) ++forms;
      }
    } else if (xml.isEndElement() && xml.name() == QLatin1String("message")) {
      c.sources.insert(source);
      const bool empty = numerus ? forms < 2 : translation.trimmed().isEmpty();
      if (unfinished || empty) c.untranslated.insert(source);
    }
  }
  return c;
}

QString sourceDir() { return QString::fromStdString(test::sourceDir().string()); }

}  // namespace

class TranslationTest : public QObject {
  Q_OBJECT
private slots:
  void italianIsCompleteAndCurrent() {
    const Catalogue it = readTs(sourceDir() + "/translations/mvreid_it.ts");
    QVERIFY(it.sources.size() > 50);
    QVERIFY2(it.untranslated.empty(), qPrintable("untranslated: " + QStringList(it.untranslated.begin(), it.untranslated.end()).join("; ")));

    // lupdate over today's sources into a scratch catalogue: same set of texts.
    QTemporaryDir tmp;
    const QString scratch = tmp.filePath("scratch_it.ts");
    QStringList args{"-no-obsolete", "-locations", "none", "-silent", "-tr-function-alias",
                     "QT_TRANSLATE_NOOP+=MVREID_OPTION_TEXT"};
    for (const QString& dir : {QStringLiteral("/widgets"), QStringLiteral("/app/studio")}) {
      QDir d(sourceDir() + dir);
      for (const QString& f : d.entryList({"*.cpp", "*.hpp"}, QDir::Files)) args << d.filePath(f);
    }
    // The declared options' texts (core/*/*.cpp, MVREID_OPTION_TEXT).
    QDir core(sourceDir() + "/core");
    for (const QString& module : core.entryList(QDir::Dirs | QDir::NoDotAndDotDot)) {
      QDir d(core.filePath(module));
      for (const QString& f : d.entryList({"*.cpp"}, QDir::Files)) args << d.filePath(f);
    }
    args << "-ts" << scratch;
    QString lupdate = QLibraryInfo::path(QLibraryInfo::BinariesPath) + "/lupdate";
    if (!QFile::exists(lupdate)) lupdate = "lupdate";
    QProcess p;
    p.start(lupdate, args);
    QVERIFY2(p.waitForFinished(60000) && p.exitCode() == 0, qPrintable(QString::fromLocal8Bit(p.readAllStandardError())));
    const Catalogue current = readTs(scratch);
    QStringList stale;
    for (const QString& s : current.sources) {
      if (!it.sources.count(s)) stale << s;
    }
    QVERIFY2(stale.isEmpty(), qPrintable("run update_translations and translate: " + stale.join("; ")));
  }

  void windowSpeaksItalian() {
    const QString qm = QString::fromStdString((std::filesystem::path(MVREID_BINARY_DIR) / "packaging" / "mvreid_it.qm").string());
    QVERIFY2(QFile::exists(qm), qPrintable("missing " + qm + " (built with mvreid-studio)"));
    QTranslator translator;
    QVERIFY(translator.load(qm));
    QCoreApplication::installTranslator(&translator);
    {
      MainWindow w;
      QStringList menus;
      for (QAction* a : w.menuBar()->actions()) menus << a->text();
      QVERIFY2(menus.contains("&Modifica") && menus.contains("&Aiuto"), qPrintable(menus.join(",")));
      const auto* joints = w.findChild<QTableWidget*>("jointList");
      QVERIFY(joints);
      QCOMPARE(joints->item(0, 0)->text(), QString("Testa"));
      QCOMPARE(joints->item(13, 0)->text(), QString("Caviglia sinistra"));
    }
    QCoreApplication::removeTranslator(&translator);
    MainWindow english;
    QStringList menus;
    for (QAction* a : english.menuBar()->actions()) menus << a->text();
    QVERIFY(menus.contains("&Edit"));
  }
};

QTEST_MAIN(TranslationTest)
#include "translation_test.moc"
