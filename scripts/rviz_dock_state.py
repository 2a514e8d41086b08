#!/usr/bin/python3
"""Prints the hex `QMainWindow State` of an RViz layout with the 3D view in the centre, the
Displays panel on the left, the rear and front camera Image displays stacked on the right and the
Time panel at the bottom, for a 1280x800 window (what config/rviz/simulation.rviz uses).

RViz restores dock widgets by object name: panels by their name ("Displays", "Time"), an Image
display's dock by the display's name ("Rear camera", "Front camera"), the toolbar as "Tools".
RViz itself can only save a layout from its GUI (File > Save Config), which a headless machine
has not; this builds the same Qt state offscreen:
    QT_QPA_PLATFORM=offscreen scripts/rviz_dock_state.py [LEFT_PX RIGHT_PX]
and the result goes into the .rviz file's `Window Geometry: QMainWindow State:`.
"""
import sys

from PyQt5.QtCore import Qt
from PyQt5.QtWidgets import QApplication, QDockWidget, QLabel, QMainWindow, QToolBar


def main():
    left, right = (int(a) for a in sys.argv[1:3]) if len(sys.argv) == 3 else (290, 440)
    app = QApplication(sys.argv[:1])
    w = QMainWindow()
    w.setCentralWidget(QLabel("render panel"))
    tools = QToolBar("Tools")
    tools.setObjectName("Tools")
    w.addToolBar(Qt.TopToolBarArea, tools)
    w.menuBar().addMenu("File")
    w.statusBar().showMessage("RViz is ready.")

    def dock(name, area):
        d = QDockWidget(name)
        d.setObjectName(name)
        d.setWidget(QLabel(name))
        w.addDockWidget(area, d)
        return d

    displays = dock("Displays", Qt.LeftDockWidgetArea)
    rear = dock("Rear camera", Qt.RightDockWidgetArea)
    front = dock("Front camera", Qt.RightDockWidgetArea)
    w.splitDockWidget(rear, front, Qt.Vertical)
    dock("Time", Qt.BottomDockWidgetArea)
    w.resize(1280, 800)
    w.show()
    for _ in range(5):
        app.processEvents()
    w.resizeDocks([displays, rear], [left, right], Qt.Horizontal)
    w.resizeDocks([rear, front], [340, 340], Qt.Vertical)
    for _ in range(5):
        app.processEvents()
    print(bytes(w.saveState()).hex())


if __name__ == "__main__":
    main()
