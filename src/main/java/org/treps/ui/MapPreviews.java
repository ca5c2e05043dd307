package org.treps.ui;

import org.treps.model.HeightMap;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;

/**
 * A tab's Colour, Height and Normal pictures in its image pane, and which maps they were drawn from: a picture is
 * drawn again only when its map changed, since every chain edit reaches the tab as a history change. The Lit picture
 * is {@link LitPreview}'s. On the event thread only.
 */
final class MapPreviews {
    private final ImagePane image;
    private final Runnable normalChanged;
    private HeightMap shownHeight;
    private NormalMap shownNormal;
    private RgbaImage shownColour;
    private int liveUpdates;

    /** @param normalChanged runs after the Normal picture changed (the Lit preview is lit from the normals) */
    MapPreviews(ImagePane image, Runnable normalChanged) {
        this.image = image;
        this.normalChanged = normalChanged;
    }

    /** A painting just opened: its colour, and no maps until a build or an import. */
    void open(RgbaImage colour) {
        shownColour = colour;
        image.setImage(PreviewMode.COLOUR, PreviewImages.colour(colour));
        showHeight(null);
        showNormal(null);
    }

    /** Shows the maps in effect, drawing only those that are not shown already. */
    void show(HeightMap h, NormalMap n) {
        if (h != shownHeight) showHeight(h);
        if (n != shownNormal) {
            showNormal(n);
            normalChanged.run();
        }
    }

    /** Draws both maps again whatever was shown: a cancelled or failed build left its partial height in the pane. */
    void redraw(HeightMap h, NormalMap n) {
        showHeight(h);
        showNormal(n);
    }

    /** Shows a partial height map of a build under way (the live view). */
    void liveHeight(HeightMap partial) {
        liveUpdates++;
        showHeight(partial);
    }

    /** Shows {@code colour} in the Colour picture unless it shows it already. */
    void colour(RgbaImage colour) {
        if (colour == shownColour) return;
        shownColour = colour;
        image.setImage(PreviewMode.COLOUR, PreviewImages.colour(colour));
    }

    /** How many live height maps the builds have shown. */
    int liveUpdates() { return liveUpdates; }

    private void showHeight(HeightMap h) {
        image.setImage(PreviewMode.HEIGHT, h == null ? null : PreviewImages.height(h));
        shownHeight = h;
    }

    private void showNormal(NormalMap n) {
        image.setImage(PreviewMode.NORMAL, n == null ? null : PreviewImages.normal(n));
        shownNormal = n;
    }
}
