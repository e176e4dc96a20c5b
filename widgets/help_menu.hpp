#pragma once
// The studio's Help menu: the keyboard shortcuts and the About box (versions of the libraries).

#include <QObject>

class QMenuBar;
class QWidget;

namespace mvreid {

class HelpMenu : public QObject {
  Q_OBJECT
 public:
  // Adds the menu to `bar`; its dialogs open over `window`.
  static void addTo(QMenuBar* bar, QWidget* window);
  static void showShortcuts(QWidget* parent);
  static void showAbout(QWidget* parent);
};

}  // namespace mvreid
