package org.treps.ui;

/** What the image pane shows. */
enum PreviewMode {
    COLOUR("Colour", "The painting as painted"),
    HEIGHT("Height", "The height map of the last build: black is bare canvas, white the thickest paint"),
    NORMAL("Normal", "The normal map of the last build (flat canvas is light blue)"),
    LIT("Lit", "The surface lit from the top left, as the 3D viewer would show it");

    final String label;
    final String tooltip;

    PreviewMode(String label, String tooltip) {
        this.label = label;
        this.tooltip = tooltip;
    }
}
