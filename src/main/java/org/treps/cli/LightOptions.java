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
        return lights(positions, List.of(), colours, fallback);
    }

    /**
     * Point lights from {@code positions} ("X,Y,Z", canvas units, y down), then directional lights from
     * {@code directions} ("X,Y,Z" towards the light: x right, y up the canvas, z out; normalised here); colour i goes
     * with light i in that order, the last colour repeats, white by default; {@code fallback} when neither is given.
     */
    public static List<Light> lights(List<String> positions, List<String> directions, List<String> colours, Light fallback) {
        List<Light> lights = new ArrayList<>();
        if (positions.isEmpty() && directions.isEmpty()) positions = List.of(fallback.x() + "," + fallback.y() + "," + fallback.z());
        if (positions.size() + directions.size() > Lighting.MAX_LIGHTS)
            throw new BadInputException("at most " + Lighting.MAX_LIGHTS + " lights (--light and --light-dir together)");
        for (int i = 0; i < positions.size() + directions.size(); i++) {
            boolean directional = i >= positions.size();
            String text = directional ? directions.get(i - positions.size()) : positions.get(i);
            double[] p = directional ? direction(text) : position(text);
            double[] c = colours.isEmpty() ? new double[] {1, 1, 1} : colour(colours.get(Math.min(i, colours.size() - 1)));
            lights.add(new Light(p[0], p[1], p[2], c[0], c[1], c[2], directional));
        }
        return lights;
    }

    /** "X,Y,Z" towards a light at infinity; any length but zero. */
    public static double[] direction(String text) {
        double[] d;
        try {
            d = position(text);
        } catch (BadInputException e) {
            throw new BadInputException(e.getMessage().replace("--light '", "--light-dir '").replace("e.g. 0.3,0.3,0.6", "e.g. -1,1,1"));
        }
        if (d[0] * d[0] + d[1] * d[1] + d[2] * d[2] < 1e-18) throw new BadInputException("--light-dir '" + text + "': the direction must not be 0,0,0");
        return d;
    }
}
