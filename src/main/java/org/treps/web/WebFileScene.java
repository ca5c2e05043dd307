package org.treps.web;

import java.util.Map;
import org.treps.render.Lighting;
import org.treps.render.Relief;
import org.treps.render.Shading;

/**
 * A {@link WebScene} whose maps stay in their files' samples ({@link WebMapFiles}): what {@code treps web} exports a
 * canvas longer than {@link WebScene#PREVIEW_ABOVE} texels from, read from {@code --colour}, {@code --normal} and
 * {@code --height}, so that a 16k painting's page needs no 12 GB heap (docs/performance.md). The same page, byte for
 * byte, as the scene of the same maps held whole.
 */
public record WebFileScene(String title, WebMapFiles maps, Shading shading, Lighting lighting, Relief reliefSettings, boolean fullHorizons) {
    public WebFileScene {
        if (!WebShaders.MODELS.contains(shading))
            throw new IllegalArgumentException("the web page draws phong, blinn-phong or cook-torrance, not " + shading.cliName());
        if (!WebPyramid.applies(maps.width(), maps.height()))
            throw new IllegalArgumentException(maps.width() + "x" + maps.height() + " goes as one set of maps: read it whole into a WebScene");
        if (!maps.relief()) reliefSettings = Relief.NONE;
    }

    Map<String, Object> json() {
        return WebScene.json(title, maps.width(), maps.height(), shading, lighting, reliefSettings, maps.relief() ? maps.depthPx() / maps.width() : null);
    }
}
