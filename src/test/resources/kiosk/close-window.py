#!/usr/bin/env python3
"""Asks every X window titled TITLE to close, as a window manager's close button or Alt+F4 does: a
WM_PROTOCOLS client message carrying WM_DELETE_WINDOW (KioskProcessTest; Xvfb has no window manager).
Prints how many windows it asked; exits 1 when none has that title."""
import sys

from Xlib import X, display, protocol

title = sys.argv[1]
d = display.Display()
protocols, delete = d.intern_atom("WM_PROTOCOLS"), d.intern_atom("WM_DELETE_WINDOW")


def windows(w):
    yield w
    for child in w.query_tree().children:
        yield from windows(child)


asked = 0
for w in windows(d.screen().root):
    try:
        if w.get_wm_name() != title or delete not in (w.get_wm_protocols() or []):
            continue
    except Exception:  # a window that went away while we looked
        continue
    w.send_event(protocol.event.ClientMessage(window=w, client_type=protocols, data=(32, [delete, X.CurrentTime, 0, 0, 0])))
    asked += 1
d.sync()
print(asked)
sys.exit(0 if asked else 1)
