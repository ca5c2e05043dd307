package org.treps.rti;

import java.util.Locale;
import org.treps.model.BadInputException;

/**
 * The functions of the light direction an RTI file stores per-pixel coefficients of. Both take the unit
 * vector towards the light, x to the canvas right, y to the canvas top, z out of the canvas.
 */
public enum RtiBasis {
    /**
     * Polynomial texture map (Malzbender et al. 2001), in OpenLIME's order: 1, x, y, x², xy, y². A PTM file
     * stores the same six in RTIViewer's order (x², y², xy, x, y, 1), see {@link PtmFile}.
     */
    PTM("ptm", 6) {
        @Override void weights(double x, double y, double z, double[] out) {
            out[0] = 1;
            out[1] = x;
            out[2] = y;
            out[3] = x * x;
            out[4] = x * y;
            out[5] = y * y;
        }
    },
    /**
     * Hemispherical harmonics of order 3, exactly as OpenLIME evaluates them ({@code HSH.lightWeights} in its
     * ShaderRTI.js): its rounded π, and the polar angle held at least 0.15 rad above the horizon, so a fit
     * made with these weights relights there as it was fitted.
     */
    HSH("hsh", 9) {
        @Override void weights(double x, double y, double z, double[] out) {
            double pi = OPENLIME_PI;
            double phi = Math.atan2(y, x);
            if (phi < 0) phi = 2 * pi + phi;
            double theta = Math.min(Math.acos(Math.max(-1, Math.min(1, z))), pi / 2 - HSH_MIN_ELEVATION);
            double cosP = Math.cos(phi), cosT = Math.cos(theta), cosT2 = cosT * cosT;
            double root = Math.sqrt(Math.max(0, cosT - cosT2));
            out[0] = 1 / Math.sqrt(2 * pi);
            out[1] = Math.sqrt(6 / pi) * (cosP * root);
            out[2] = Math.sqrt(3 / (2 * pi)) * (-1 + 2 * cosT);
            out[3] = Math.sqrt(6 / pi) * (root * Math.sin(phi));
            out[4] = Math.sqrt(30 / pi) * (Math.cos(2 * phi) * (-cosT + cosT2));
            out[5] = Math.sqrt(30 / pi) * (cosP * (-1 + 2 * cosT) * root);
            out[6] = Math.sqrt(5 / (2 * pi)) * (1 - 6 * cosT + 6 * cosT2);
            out[7] = Math.sqrt(30 / pi) * ((-1 + 2 * cosT) * root * Math.sin(phi));
            out[8] = Math.sqrt(30 / pi) * ((-cosT + cosT2) * Math.sin(2 * phi));
        }
    };

    /** OpenLIME's shader uses 3.1415 for π; the fit must use the same number to match it. */
    static final double OPENLIME_PI = 3.1415;
    static final double HSH_MIN_ELEVATION = 0.15;

    private final String cliName;
    private final int terms;

    RtiBasis(String cliName, int terms) {
        this.cliName = cliName;
        this.terms = terms;
    }

    /** The name on the command line and in Relight's info.json "type". */
    public String cliName() { return cliName; }

    /** Coefficients per colour channel. */
    public int terms() { return terms; }

    /** Writes the {@link #terms()} basis values for the unit light direction x,y,z into {@code out}. */
    abstract void weights(double x, double y, double z, double[] out);

    public double[] weights(double x, double y, double z) {
        double[] out = new double[terms];
        weights(x, y, z, out);
        return out;
    }

    /** @throws BadInputException naming the accepted values */
    public static RtiBasis parse(String name) {
        for (RtiBasis b : values()) if (b.cliName.equalsIgnoreCase(name.trim())) return b;
        throw new BadInputException("--type '" + name + "': use ptm or hsh");
    }

    @Override public String toString() { return cliName.toUpperCase(Locale.ROOT); }
}
