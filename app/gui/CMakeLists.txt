# pathlab-gui: the Qt desktop app (issue 5). Nothing is built here yet.
