package org.treps.cli;

import java.util.Locale;
import org.treps.compose.BuildOptions;
import org.treps.compose.colour.ColourCanvas;
import org.treps.compose.colour.ColourMix;
import picocli.CommandLine;

/** Parses --colour-mix and --ground, the colour compositing choice of build, render, view and kiosk. */
final class ColourChoice {
    private ColourChoice() {}

    /** @param mix alpha or km; null gives {@code fallback} */
    static BuildOptions.Colour parse(CommandLine cl, String mix, String ground, ColourMix fallback) {
        ColourMix m = fallback;
        if (mix != null) {
            m = ColourMix.parse(mix);
            if (m == null) throw new CommandLine.ParameterException(cl, "--colour-mix must be alpha or km, was " + mix);
        }
        return new BuildOptions.Colour(m, ground(cl, ground));
    }

    static int ground(CommandLine cl, String ground) {
        if (ground == null) return ColourCanvas.WHITE;
        String hex = ground.startsWith("#") ? ground.substring(1) : ground;
        if (!hex.matches("[0-9a-fA-F]{6}"))
            throw new CommandLine.ParameterException(cl, "--ground must be a colour #RRGGBB, was " + ground);
        return Integer.parseInt(hex.toLowerCase(Locale.ROOT), 16);
    }
}
