# qt_ui: the desktop application `agewalk` (Qt 5 widgets over viz/analysis/engine).
# Filled by the desktop-app issue.
