package org.treps.web;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.treps.io.Json;
import org.treps.model.CameraSettings;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.render.Light;
import org.treps.render.Lighting;
import org.treps.render.Relief;
import org.treps.render.ReliefMaps;
import org.treps.render.RenderMode;
import org.treps.render.Shading;
import org.treps.render.TextureFit;
import org.treps.render.Varnish;

/**
 * What a web page shows: the maps, the model, the lighting and the relief it opens with. The page's state starts
 * here and then follows the pointer, the keys and the URL fragment.
 *
 * @param relief the baked height field, or null (the page then draws no shadows, occlusion or parallax)
 * @param reliefSettings the shadows, occlusion, light size and eye the page opens with (ignored without {@code relief})
 * @param fullHorizons whether the horizon maps go as the desktop's, 8 bits at full size whatever their weight (else rounded to
 *     {@link WebMaps#HORIZON_LEVELS} levels and fitted by {@link WebMaps#horizonFactor})
 */
public record WebScene(String title, RgbaImage colour, NormalMap normals, ReliefMaps relief,
                       Shading shading, Lighting lighting, Relief reliefSettings, boolean fullHorizons) {
    public WebScene {
        if (!WebShaders.MODELS.contains(shading))
            throw new IllegalArgumentException("the web page draws phong, blinn-phong or cook-torrance, not " + shading.cliName());
        if (normals.width() != colour.width() || normals.height() != colour.height())
            throw new IllegalArgumentException("normals " + normals.width() + "x" + normals.height() + " and colour "
                    + colour.width() + "x" + colour.height() + " differ in size");
        if (relief != null && !relief.heights().sameSize(colour.width(), colour.height()))
            throw new IllegalArgumentException("the height field and the colour image differ in size");
        if (relief == null) reliefSettings = Relief.NONE;
    }

    /** With the horizons fitted to the page's weight (see {@link WebMaps#horizonFactor}). */
    public WebScene(String title, RgbaImage colour, NormalMap normals, ReliefMaps relief, Shading shading, Lighting lighting, Relief reliefSettings) {
        this(title, colour, normals, relief, shading, lighting, reliefSettings, false);
    }

    /** The longest side of the overview a large canvas shows first, while the tiles its view needs load (WebPyramid). */
    public static final int PREVIEW_SIDE = 512;
    /**
     * Canvases longer than this go as an overview and tiles (WebPyramid). Below it the full maps come up about as
     * soon (the sample's, 1024x768: 0.6-0.8 s), and an overview would add weight: the sample's, at 512x384, 2.9 MB to
     * a 6.1 MB page.
     */
    public static final int PREVIEW_ABOVE = 2048;

    /** The same view of other maps (a level of detail's). */
    WebScene with(RgbaImage colour, NormalMap normals, ReliefMaps relief) {
        return new WebScene(title, colour, normals, relief, shading, lighting, reliefSettings, fullHorizons);
    }

    /** Every map shrunk by {@code f} (box filter, render.TextureFit), the relief keeping its size in canvas widths. */
    WebScene shrunk(int f) {
        return new WebScene(title, TextureFit.shrink(colour, f), TextureFit.shrink(normals, f), relief == null ? null : relief.shrink(f),
                shading, lighting, reliefSettings, fullHorizons);
    }

    /**
     * A face box's physical width, metres: the distance from the camera is the focal length times this over the box's
     * width in pixels, as the desktop tracker measures it without eyes (track.DistanceEstimator.FACE_BOX_M).
     */
    public static final double FACE_BOX_M = 0.15;

    /** The One Euro filter's cutoff of its speed estimate, Hz (track.OneEuroFilter's, the paper's 1 Hz). */
    public static final double DERIVATIVE_CUTOFF_HZ = 1.0;
    /** A gap without a face shorter than this is a detector dropout and the filter carries on (track.PoseSmoother's). */
    public static final double DROPOUT_SECONDS = 0.2;

    /** How long the glide back to a face found again takes, seconds (track.PoseSmoother's). */
    public static final double RECOVER_SECONDS = 0.5;

    /** The time constant of the distance's low-pass, seconds (track.DistanceEstimator.SMOOTHING_SECONDS). */
    public static final double DISTANCE_SMOOTHING_SECONDS = 0.12;
    /** A face seen again after this long without one starts the distance afresh (track.FacePicker.OWNER_GONE_SECONDS). */
    public static final double FACE_GONE_SECONDS = 0.5;

    /**
     * The head-coupled window's numbers as scene.js carries them, the kiosk's defaults (model.CameraSettings): camera,
     * eye in the face box, screen, smoothing of the eye and of its distance, and what to do when the face is lost (hold,
     * ease to the rest point).
     */
    public static Map<String, Object> camera() {
        CameraSettings c = CameraSettings.defaults();
        return Json.object("fovDegrees", c.fovDegrees(), "eyeX", c.eyeX(), "eyeY", c.eyeY(), "scaleFactor", c.scaleFactor(),
                "distanceScale", c.distanceScale(), "cameraXM", c.cameraXM(), "cameraYM", c.cameraYM(), "cameraZM", c.cameraZM(),
                "screenWidthM", c.screenWidthM(), "faceBoxM", FACE_BOX_M,
                "minCutoffHz", c.minCutoffHz(), "beta", c.beta(), "derivativeCutoffHz", DERIVATIVE_CUTOFF_HZ, "dropoutSeconds", DROPOUT_SECONDS,
                "distanceSmoothingSeconds", DISTANCE_SMOOTHING_SECONDS, "faceGoneSeconds", FACE_GONE_SECONDS,
                "holdSeconds", c.holdSeconds(), "easeSeconds", c.easeSeconds(), "recoverSeconds", RECOVER_SECONDS,
                "centreX", c.centreX(), "centreY", c.centreY());
    }

    /** The scene as the page's script reads it (scene.js): everything but the maps. */
    Map<String, Object> json() {
        return json(title, colour.width(), colour.height(), shading, lighting, reliefSettings, relief == null ? null : relief.depthInCanvasWidths());
    }

    /** scene.js for a {@code width x height} canvas whose relief stands {@code depth} canvas widths (null: no relief). */
    static Map<String, Object> json(String title, int width, int height, Shading shading, Lighting l, Relief r, Double depth) {
        List<Object> lights = new ArrayList<>();
        for (Light light : l.lights())
            lights.add(Json.object("x", light.x(), "y", light.y(), "z", light.z(), "colour", List.of(light.red(), light.green(), light.blue()),
                    "directional", light.directional()));
        RenderMode m = l.mode();
        Varnish v = l.varnish();
        Object eye = r.eye() == null ? null : List.of(r.eye().x(), r.eye().y(), r.eye().z());
        return Json.object(
                "title", title,
                "width", width, "height", height,
                "shader", shading.cliName(),
                "lights", lights,
                "ambient", l.ambient(), "diffuse", l.diffuse(), "specular", l.specular(), "shininess", l.shininess(),
                "attenuationRadius", l.attenuationRadius(), "viewer", List.of(l.viewerX(), l.viewerY(), l.viewerZ()),
                "roughness", l.roughness(), "f0", l.f0(), "bump", l.bumpStrength(),
                "mode", Json.object("kind", m.kind().cliName(), "seDiffuse", m.seDiffuse(), "seSpecular", m.seSpecular(),
                        "seExponent", m.seExponent(), "gain", m.gain(), "rakingElevation", m.rakingElevation(),
                        "rakingAzimuth", m.rakingAzimuth(), "unsharpGain", m.unsharpGain(), "unsharpRadius", m.unsharpRadius()),
                "varnish", Json.object("gloss", v.gloss(), "roughness", v.roughness(), "blurTexels", v.blurTexels()),
                "linearLight", l.linearLight(),
                "camera", camera(),
                "relief", depth == null ? null : Json.object("depth", depth, "shadows", r.shadows(),
                        "occlusion", r.occlusion(), "lightSize", r.lightSize(), "eye", eye));
    }
}
