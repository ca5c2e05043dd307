package org.treps.cli;

import java.util.Locale;
import org.treps.compose.relief.ReliefDepth;
import org.treps.model.BadInputException;
import org.treps.model.HeightMap;
import org.treps.render.Relief;
import org.treps.render.ReliefMaps;
import picocli.CommandLine.Option;

/** The relief options render, view and kiosk share: depth, shadows, light size, occlusion, and render's eye. */
final class ReliefOptions {
    @Option(names = "--depth", paramLabel = "PX",
            description = "Pixels (of the colour image) that a height of 1 stands; default: the chain's NormalMap strength ("
                    + "8 for the presets and for maps read with --height).")
    Double depth;

    @Option(names = "--shadows", paramLabel = "on|off", defaultValue = "on",
            description = "Cast soft self-shadows from every light when there is a height map (default: ${DEFAULT-VALUE}).")
    String shadows;

    @Option(names = "--light-size", paramLabel = "W",
            description = "Light diameter in canvas widths: a larger light gives a wider penumbra (default " + Relief.DEFAULT_LIGHT_SIZE + ").")
    Double lightSize;

    @Option(names = "--occlusion", paramLabel = "on|off", defaultValue = "on",
            description = "Ambient occlusion from the height map on the ambient light (default: ${DEFAULT-VALUE}).")
    String occlusion;

    /** The relief for {@code eye} (may be null: head-on) under these options. */
    Relief relief(Relief.Eye eye) {
        boolean s = onOff("--shadows", shadows), o = onOff("--occlusion", occlusion);
        double size = lightSize == null ? Relief.DEFAULT_LIGHT_SIZE : lightSize;
        if (!(size >= 0 && size <= 10)) throw new BadInputException("--light-size " + size + ": need 0 to 10 canvas widths");
        return new Relief(s, size, o, eye);
    }

    /** The depth to use: --depth, else {@code chainDepth} (the chain's NormalMap strength, or the default for read maps). */
    double depth(Double chainDepth) {
        if (depth != null) {
            if (!(depth >= 0 && depth <= 1000)) throw new BadInputException("--depth " + depth + ": need 0 to 1000 pixels");
            return depth;
        }
        return chainDepth != null ? chainDepth : ReliefDepth.DEFAULT_PX;
    }

    /** The baked maps of {@code heights} (null: none) at the depth these options give. */
    ReliefMaps maps(HeightMap heights, Double chainDepth) {
        return heights == null ? null : ReliefMaps.bake(heights, depth(chainDepth));
    }

    static boolean onOff(String option, String value) {
        return switch (value.toLowerCase(Locale.ROOT)) {
            case "on", "true", "yes" -> true;
            case "off", "false", "no" -> false;
            default -> throw new BadInputException(option + " '" + value + "': need on or off");
        };
    }
}
