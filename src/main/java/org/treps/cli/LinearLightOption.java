package org.treps.cli;

import org.treps.model.BadInputException;
import picocli.CommandLine.Option;

/** {@code --linear-light on|off}: whether the lit colour is shaded in linear light (render.Lighting#linearLight). */
final class LinearLightOption {
    @Option(names = "--linear-light", paramLabel = "on|off",
            description = "Shade in linear light: decode the colour from sRGB, light it, encode the result (docs/rendering.md). "
                    + "Default: on for a capture folder, whose colour is a measured albedo; off otherwise.")
    String value;

    /** Whether to shade in linear light; {@code capture}: the colour is a capture's albedo. */
    boolean on(boolean capture) {
        if (value == null) return capture;
        return switch (value) {
            case "on" -> true;
            case "off" -> false;
            default -> throw new BadInputException("--linear-light '" + value + "': must be on or off");
        };
    }
}
