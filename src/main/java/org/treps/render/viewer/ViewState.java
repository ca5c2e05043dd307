package org.treps.render.viewer;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.jogamp.java3d.Transform3D;
import org.treps.io.AtomicFiles;
import org.treps.io.InputFiles;
import org.treps.io.Json;
import org.treps.model.BadInputException;
import org.treps.render.Light;
import org.treps.render.Lighting;
import org.treps.render.Relief;
import org.treps.render.RenderMode;
import org.treps.render.Shading;
import org.treps.render.Varnish;

/**
 * What a viewer shows, as a small JSON file (docs/rendering.md, "View state"): the shader, the lights, the material,
 * the inspection mode and its parameters, the varnish, the relief switches and the view transform (zoom, pan, orbit). RTI users
 * save and restore views; the snapshot PNG goes beside it.
 */
public record ViewState(Shading shading, Lighting lighting, Relief relief, double[] view) {
    public static final int VERSION = 1;

    /** The state of {@code viewer} now. */
    public static ViewState of(CanvasViewer viewer, Shading shading) {
        double[] m = new double[16];
        viewer.viewTransform().get(m);
        return new ViewState(shading, viewer.userLighting(), viewer.userRelief(), m);
    }

    /** Applies the lighting, mode, relief and view to {@code viewer} (its shading was fixed when it was built). */
    public void applyTo(CanvasViewer viewer) {
        viewer.setLighting(lighting);
        viewer.setRelief(relief);
        viewer.setViewTransform(new Transform3D(view));
    }

    /** The state as the JSON of docs/rendering.md, "View state" (names and layout as version 1 has always had them). */
    public String toJson() {
        List<Object> lights = new ArrayList<>();
        for (Light l : lighting.lights())
            lights.add(Json.object("x", l.x(), "y", l.y(), "z", l.z(), "colour", new double[] {l.red(), l.green(), l.blue()},
                    "directional", l.directional()));
        RenderMode m = lighting.mode();
        Varnish coat = lighting.varnish();
        return Json.write(Json.object(
                "version", VERSION,
                "shader", shading.cliName(),
                "lights", lights,
                "ambient", lighting.ambient(),
                "diffuse", lighting.diffuse(),
                "specular", lighting.specular(),
                "shininess", lighting.shininess(),
                "attenuationRadius", lighting.attenuationRadius(),
                "viewer", new double[] {lighting.viewerX(), lighting.viewerY(), lighting.viewerZ()},
                "roughness", lighting.roughness(),
                "f0", lighting.f0(),
                "bump", lighting.bumpStrength(),
                "mode", Json.object("name", m.kind().cliName(), "seDiffuse", m.seDiffuse(), "seSpecular", m.seSpecular(),
                        "seExponent", m.seExponent(), "gain", m.gain(), "rakingElevation", m.rakingElevation(),
                        "rakingAzimuth", m.rakingAzimuth(), "unsharpGain", m.unsharpGain(), "unsharpRadius", m.unsharpRadius()),
                "varnish", Json.object("gloss", coat.gloss(), "roughness", coat.roughness(), "blurTexels", coat.blurTexels()),
                "relief", Json.object("shadows", relief.shadows(), "occlusion", relief.occlusion(), "lightSize", relief.lightSize()),
                "view", view));
    }

    /**
     * Writes {@code json} and, beside it (same name, .png), {@code snapshot} (may be null); both atomically, and
     * neither when either would replace one of {@code inputs} (the colour image, maps and settings the viewer shows:
     * {@code --view-state art.json} beside {@code --colour art.png} names the colour image as the snapshot).
     *
     * @throws BadInputException naming the file that would replace an input, before anything is written
     */
    public void save(Path json, java.awt.image.BufferedImage snapshot, InputFiles inputs) {
        Path png = snapshotOf(json);
        inputs.refuse(json);
        if (snapshot != null) {
            inputs.refuse(png);
            if (InputFiles.same(png, json))
                throw new BadInputException(json, "is also the name of its snapshot; name the view state FILE.json");
        }
        String text = toJson();
        AtomicFiles.write(json, temp -> Files.writeString(temp, text, StandardCharsets.UTF_8), inputs.toArray());
        if (snapshot != null) org.treps.io.ImageFiles.writePng(snapshot, png, inputs.toArray());
    }

    /** The snapshot's path for a state file: the same name with .png. */
    public static Path snapshotOf(Path json) {
        String name = json.getFileName().toString();
        int dot = name.lastIndexOf('.');
        return json.resolveSibling((dot > 0 ? name.substring(0, dot) : name) + ".png");
    }

    /** @throws BadInputException naming the file and what is wrong with it */
    public static ViewState read(Path json) {
        String text;
        try {
            text = Files.readString(json, StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw new BadInputException(json, "cannot read the view state: " + e.getMessage(), e);
        }
        try {
            return parse(text);
        } catch (IllegalArgumentException | ClassCastException | NullPointerException | IndexOutOfBoundsException e) {
            throw new BadInputException(json, "not a TRePS view state: " + e.getMessage(), e);
        }
    }

    @SuppressWarnings("unchecked")
    static ViewState parse(String text) {
        Map<String, Object> o = (Map<String, Object>) Json.read(text);
        if (num(o, "version") != VERSION) throw new IllegalArgumentException("version " + o.get("version") + ", this TRePS reads " + VERSION);
        List<Light> lights = new ArrayList<>();
        for (Object lo : (List<Object>) o.get("lights")) {
            Map<String, Object> l = (Map<String, Object>) lo;
            double[] c = numbers(l.get("colour"), 3);
            lights.add(new Light(num(l, "x"), num(l, "y"), num(l, "z"), c[0], c[1], c[2], Boolean.TRUE.equals(l.get("directional"))));
        }
        double[] viewer = numbers(o.get("viewer"), 3);
        Map<String, Object> m = (Map<String, Object>) o.get("mode");
        RenderMode mode = new RenderMode(RenderMode.Kind.parse((String) m.get("name")), num(m, "seDiffuse"), num(m, "seSpecular"),
                num(m, "seExponent"), num(m, "gain"), num(m, "rakingElevation"), num(m, "rakingAzimuth"), num(m, "unsharpGain"),
                (int) Math.round(num(m, "unsharpRadius")));
        Lighting lighting = new Lighting(lights, num(o, "ambient"), num(o, "diffuse"), num(o, "specular"), num(o, "shininess"),
                num(o, "attenuationRadius"), viewer[0], viewer[1], viewer[2], num(o, "roughness"), num(o, "f0"), num(o, "bump"), mode, varnish(o));
        Map<String, Object> r = (Map<String, Object>) o.get("relief");
        Relief relief = new Relief(Boolean.TRUE.equals(r.get("shadows")), num(r, "lightSize"), Boolean.TRUE.equals(r.get("occlusion")), null);
        return new ViewState(Shading.parse((String) o.get("shader")), lighting, relief, numbers(o.get("view"), 16));
    }

    /** The coat; a state saved before varnish existed has none. */
    @SuppressWarnings("unchecked")
    private static Varnish varnish(Map<String, Object> o) {
        Map<String, Object> v = (Map<String, Object>) o.get("varnish");
        if (v == null) return Varnish.NONE;
        return new Varnish(num(v, "gloss"), num(v, "roughness"), (int) Math.round(num(v, "blurTexels")));
    }

    private static double num(Map<String, Object> o, String key) {
        Object v = o.get(key);
        if (!(v instanceof Double d)) throw new IllegalArgumentException("\"" + key + "\" must be a number, was " + v);
        return d;
    }

    @SuppressWarnings("unchecked")
    private static double[] numbers(Object o, int count) {
        List<Object> l = (List<Object>) o;
        if (l.size() != count) throw new IllegalArgumentException("expected " + count + " numbers, got " + l.size());
        double[] v = new double[count];
        for (int i = 0; i < count; i++) v[i] = (Double) l.get(i);
        return v;
    }

    @Override public String toString() { return String.format(Locale.ROOT, "ViewState[%s, %s]", shading, lighting.mode().describe()); }
}
