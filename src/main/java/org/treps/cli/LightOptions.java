package org.treps.cli;

import java.util.ArrayList;
import java.util.List;
import org.treps.model.BadInputException;
import org.treps.render.Light;
import org.treps.render.Lighting;

/**
 * Parses the command line's light, eye and size values ("X,Y,Z", "#RRGGBB", "WxH") into the render layer's types;
 * text parsing and its messages belong to the CLI, the render layer only takes numbers.
 */
public final class LightOptions {
    private LightOptions() {}

    /** "X,Y,Z" in canvas units, for --light. */
    public static double[] position(String text) { return point("--light", text, "0.3,0.3,0.6"); }

    /** "X,Y,Z" in canvas units for {@code option}; {@code example} goes into the message when the shape is wrong. */
    public static double[] point(String option, String text, String example) {
        String[] parts = text.split(",");
        if (parts.length != 3) throw new BadInputException(option + " '" + text + "': need X,Y,Z, e.g. " + example);
        double[] p = new double[3];
        for (int i = 0; i < 3; i++) {
            try {
                p[i] = Double.parseDouble(parts[i].trim());
            } catch (NumberFormatException e) {
                throw new BadInputException(option + " '" + text + "': '" + parts[i] + "' is not a number");
            }
            if (!Double.isFinite(p[i])) throw new BadInputException(option + " '" + text + "': values must be finite");
        }
        return p;
    }

    /** "#RRGGBB" (or RRGGBB, or the names white and warm) as r,g,b 0..1. */
    public static double[] colour(String text) {
        String t = text.trim().toLowerCase(java.util.Locale.ROOT);
        if (t.equals("white")) return new double[] {1, 1, 1};
        if (t.equals("warm")) { Light w = Light.warm(0, 0, 0); return new double[] {w.red(), w.green(), w.blue()}; }
        if (t.startsWith("#")) t = t.substring(1);
        if (!t.matches("[0-9a-f]{6}")) throw new BadInputException("--light-colour '" + text + "': need #RRGGBB, white or warm");
        int rgb = Integer.parseInt(t, 16);
        return new double[] {(rgb >> 16 & 0xff) / 255.0, (rgb >> 8 & 0xff) / 255.0, (rgb & 0xff) / 255.0};
    }

    /** "WxH" as {w, h}. */
    public static int[] size(String text) {
        String[] parts = text.toLowerCase(java.util.Locale.ROOT).split("x");
        try {
            if (parts.length == 2) {
                int w = Integer.parseInt(parts[0].trim()), h = Integer.parseInt(parts[1].trim());
                if (w > 0 && h > 0 && w <= 16384 && h <= 16384) return new int[] {w, h};
            }
        } catch (NumberFormatException e) {
            // fall through to the message
        }
        throw new BadInputException("--size '" + text + "': need WIDTHxHEIGHT with each side 1 to 16384, e.g. 1920x1080");
    }

    /** Lights from the positions and colours given; colour i goes with light i, the last colour repeats, white by default. */
    public static List<Light> lights(List<String> positions, List<String> colours, Light fallback) {
        List<Light> lights = new ArrayList<>();
        if (positions.isEmpty()) positions = List.of(fallback.x() + "," + fallback.y() + "," + fallback.z());
        if (positions.size() > Lighting.MAX_LIGHTS) throw new BadInputException("at most " + Lighting.MAX_LIGHTS + " --light options");
        for (int i = 0; i < positions.size(); i++) {
            double[] p = position(positions.get(i));
            double[] c = colours.isEmpty() ? new double[] {1, 1, 1} : colour(colours.get(Math.min(i, colours.size() - 1)));
            lights.add(new Light(p[0], p[1], p[2], c[0], c[1], c[2]));
        }
        return lights;
    }
}
