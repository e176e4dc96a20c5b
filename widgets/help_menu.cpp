#include "widgets/help_menu.hpp"

#include <QAction>
#include <QKeySequence>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <opencv2/core/version.hpp>
#include <pcl/pcl_config.h>
#include <vtkVersion.h>

namespace mvreid {

void HelpMenu::addTo(QMenuBar* bar, QWidget* window) {
  QMenu* help = bar->addMenu(tr("&Help"));
  QAction* keys = help->addAction(tr("&Keyboard shortcuts"));
  keys->setShortcut(QKeySequence::HelpContents);
  QObject::connect(keys, &QAction::triggered, window, [window] { showShortcuts(window); });
  QAction* about = help->addAction(tr("&About mvreid studio"));
  QObject::connect(about, &QAction::triggered, window, [window] { showAbout(window); });
}

void HelpMenu::showAbout(QWidget* parent) {
  QMessageBox::about(parent, tr("About mvreid studio"),
                     tr("<b>mvreid studio %1</b><br>People re-identification in calibrated multi-camera networks."
                        "<br><br>Qt %2<br>VTK %3<br>PCL %4<br>OpenCV %5")
                         .arg(QStringLiteral(MVREID_VERSION), QString::fromLatin1(qVersion()),
                              QString::fromLatin1(vtkVersion::GetVTKVersion()), QStringLiteral(PCL_VERSION_PRETTY),
                              QStringLiteral(CV_VERSION)));
}

void HelpMenu::showShortcuts(QWidget* parent) {
  const QString text = tr("<table>"
                          "<tr><td><b>Page Down, Right</b></td><td>next frame-set</td></tr>"
                          "<tr><td><b>Page Up, Left</b></td><td>previous frame-set</td></tr>"
                          "<tr><td><b>N</b></td><td>next incomplete frame-set</td></tr>"
                          "<tr><td><b>P</b></td><td>add a person (from the picked detection, if any)</td></tr>"
                          "<tr><td><b>Click</b></td><td>place the armed joint (on the image only)</td></tr>"
                          "<tr><td><b>Drag</b></td><td>move a joint (kept on the image)</td></tr>"
                          "<tr><td colspan=2>Keys act on the view under the mouse and on the joint under it, else the armed one:</td></tr>"
                          "<tr><td><b>Delete</b></td><td>clear the joint</td></tr>"
                          "<tr><td><b>V</b></td><td>toggle visible/occluded</td></tr>"
                          "<tr><td><b>M</b></td><td>swap left and right</td></tr>"
                          "<tr><td><b>A</b></td><td>accept the proposal (under the mouse, else the armed joint's)</td></tr>"
                          "<tr><td><b>Ctrl+A</b></td><td>accept the person's proposals in this view</td></tr>"
                          "<tr><td><b>Shift+A</b></td><td>accept the person's proposals in every view</td></tr>"
                          "<tr><td><b>Ctrl+Shift+C</b></td><td>copy the previous frame-set's joints where they are missing</td></tr>"
                          "<tr><td><b>I</b></td><td>assign the chosen identity to the current annotation</td></tr>"
                          "<tr><td><b>Shift+click</b></td><td>pick a detection (then I makes it an annotation)</td></tr>"
                          "<tr><td><b>Ctrl+Z; Ctrl+Y, Ctrl+Shift+Z</b></td><td>undo; redo (both go to where the edit was made)</td></tr>"
                          "<tr><td><b>J</b></td><td>joint initials always shown</td></tr>"
                          "<tr><td><b>Wheel, right drag</b></td><td>zoom, pan a view</td></tr>"
                          "<tr><td><b>F</b></td><td>fit the views</td></tr>"
                          "<tr><td><b>Double click</b></td><td>enlarge a view / back to the grid (places nothing)</td></tr>"
                          "<tr><td><b>Home</b></td><td>reset the 3D view</td></tr>"
                          "</table>")
                           .replace(QStringLiteral("</table>"),
                                    tr("<tr><td><b>Z</b></td><td>maximise the current view / back to the grid</td></tr>"
                                       "<tr><td><b>F11</b></td><td>the views only / back to the panels</td></tr>"
                                       "<tr><td><b>Space</b></td><td>play / pause the frame-sets</td></tr>"
                                       "<tr><td><b>Ctrl+Shift+O</b></td><td>open fusion results</td></tr>") +
                                        QStringLiteral("</table>"));
  QMessageBox box(parent);
  box.setWindowTitle(tr("Keyboard shortcuts"));
  box.setText(text);
  box.exec();
}

}  // namespace mvreid
