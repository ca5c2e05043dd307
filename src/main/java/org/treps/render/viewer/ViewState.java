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

    public String toJson() {
        StringBuilder s = new StringBuilder("{\n  \"version\": ").append(VERSION).append(",\n");
        s.append("  \"shader\": ").append(JsonText.quote(shading.cliName())).append(",\n  \"lights\": [");
        for (int i = 0; i < lighting.lights().size(); i++) {
            Light l = lighting.lights().get(i);
            s.append(i == 0 ? "\n" : ",\n").append("    {\"x\": ").append(n(l.x())).append(", \"y\": ").append(n(l.y())).append(", \"z\": ").append(n(l.z()))
                    .append(", \"colour\": [").append(n(l.red())).append(", ").append(n(l.green())).append(", ").append(n(l.blue()))
                    .append("], \"directional\": ").append(l.directional()).append('}');
        }
        s.append("\n  ],\n");
        field(s, "ambient", lighting.ambient());
        field(s, "diffuse", lighting.diffuse());
        field(s, "specular", lighting.specular());
        field(s, "shininess", lighting.shininess());
        field(s, "attenuationRadius", lighting.attenuationRadius());
        s.append("  \"viewer\": [").append(n(lighting.viewerX())).append(", ").append(n(lighting.viewerY())).append(", ").append(n(lighting.viewerZ())).append("],\n");
        field(s, "roughness", lighting.roughness());
        field(s, "f0", lighting.f0());
        field(s, "bump", lighting.bumpStrength());
        RenderMode m = lighting.mode();
        s.append("  \"mode\": {\"name\": ").append(JsonText.quote(m.kind().cliName()))
                .append(", \"seDiffuse\": ").append(n(m.seDiffuse())).append(", \"seSpecular\": ").append(n(m.seSpecular()))
                .append(", \"seExponent\": ").append(n(m.seExponent())).append(", \"gain\": ").append(n(m.gain()))
                .append(", \"rakingElevation\": ").append(n(m.rakingElevation())).append(", \"rakingAzimuth\": ").append(n(m.rakingAzimuth()))
                .append(", \"unsharpGain\": ").append(n(m.unsharpGain())).append(", \"unsharpRadius\": ").append(m.unsharpRadius()).append("},\n");
        Varnish coat = lighting.varnish();
        s.append("  \"varnish\": {\"gloss\": ").append(n(coat.gloss())).append(", \"roughness\": ").append(n(coat.roughness()))
                .append(", \"blurTexels\": ").append(coat.blurTexels()).append("},\n");
        s.append("  \"relief\": {\"shadows\": ").append(relief.shadows()).append(", \"occlusion\": ").append(relief.occlusion())
                .append(", \"lightSize\": ").append(n(relief.lightSize())).append("},\n");
        s.append("  \"view\": [");
        for (int i = 0; i < 16; i++) s.append(i == 0 ? "" : ", ").append(n(view[i]));
        return s.append("]\n}\n").toString();
    }

    private static void field(StringBuilder s, String name, double v) { s.append("  ").append(JsonText.quote(name)).append(": ").append(n(v)).append(",\n"); }

    private static String n(double v) { return Double.toString(v); }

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
        Map<String, Object> o = (Map<String, Object>) JsonText.parse(text);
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
