package org.treps.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.treps.render.Light;
import org.treps.rti.LightDome;
import org.treps.rti.RtiBasis;
import org.treps.rti.RtiExport;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/** {@code treps rti}: a PTM for RTIViewer or a Relight folder for OpenLIME, fitted to the exact diffuse renders. */
@Command(name = "rti", mixinStandardHelpOptions = true,
        description = "Light the canvas from a dome of directions (diffuse only), fit an RTI per pixel and write it "
                + "as a PTM (RTIViewer) or a Relight folder (OpenLIME); prints the fit's PSNR at held-out directions.")
final class RtiCommand implements Callable<Integer> {
    @Mixin SurfaceOptions maps;

    @Option(names = "--out", required = true, paramLabel = "DIR", description = "Folder to write into (created if missing).")
    Path out;

    @Option(names = "--format", paramLabel = "ptm|relight", defaultValue = "ptm",
            description = "ptm: DIR/NAME.ptm (PTM 1.2 LRGB); relight: DIR/info.json + DIR/plane_*.jpg (default: ${DEFAULT-VALUE}).")
    String format;

    @Option(names = "--type", paramLabel = "ptm|hsh", defaultValue = "ptm",
            description = "The basis: ptm (6 terms, LRGB) or hsh (hemispherical harmonics, 9 per channel; relight only) (default: ${DEFAULT-VALUE}).")
    String type;

    @Option(names = "--lights", paramLabel = "N", defaultValue = "" + LightDome.DEFAULT_LIGHTS,
            description = "Light directions, at least " + LightDome.MIN_LIGHTS + ", spread over the hemisphere above "
                    + "15 degrees elevation (default: ${DEFAULT-VALUE}).")
    int lights;

    @Mixin LinearLightOption linearLight;

    @CommandLine.Spec CommandLine.Model.CommandSpec spec;

    @Override public Integer call() {
        RtiExport.Format f = RtiExport.Format.parse(format);
        RtiBasis basis = RtiBasis.parse(type);
        if (lights < LightDome.MIN_LIGHTS)
            throw new CommandLine.ParameterException(spec.commandLine(), "--lights " + lights + ": need at least " + LightDome.MIN_LIGHTS);
        if (f == RtiExport.Format.PTM && basis != RtiBasis.PTM)
            throw new CommandLine.ParameterException(spec.commandLine(), "a .ptm file holds --type ptm only; use --format relight for hsh");
        PaintingSurfaces.Surface surface = maps.surface();
        boolean linear = linearLight.on(surface.capture());   // render's rule: a capture's albedo is lit in linear light
        RtiExport.Report report;
        try (ConsoleProgress progress = new ConsoleProgress("rti fit " + name() + " (rows)")) {
            report = RtiExport.run(surface.colour(), surface.normals(), linear, f, basis, lights, out, name(), progress, surface.inputs().toArray());
        }
        PrintWriter o = spec.commandLine().getOut();
        for (Path p : report.files()) o.println("wrote " + p);
        for (int i = 0; i < report.psnr().length; i++) {
            Light l = report.heldOut().get(i);
            o.println(String.format(Locale.ROOT, "held-out light %.3f,%.3f,%.3f: PSNR %.1f dB", l.x(), l.y(), l.z(), report.psnr()[i]));
        }
        o.flush();
        return Main.OK;
    }

    /** The .ptm's name: the painting folder's (or image's) name without an extension. */
    private String name() {
        Path p = maps.painting != null ? maps.painting : maps.colour;
        if (p == null) return "canvas";
        Path abs = p.toAbsolutePath().normalize();
        if (abs.getFileName().toString().equalsIgnoreCase("painting.xml") && abs.getParent() != null) abs = abs.getParent();
        String n = abs.getFileName().toString();
        int dot = n.lastIndexOf('.');
        return dot > 0 ? n.substring(0, dot) : n;
    }
}
