package org.treps.model;

/**
 * The version of this TRePS, from one place: the pom's {@code <version>}, which Maven writes into the jar's manifest
 * (Implementation-Version). Classes run from target/classes (the test run) have no manifest; Surefire passes the same
 * pom version as the system property {@code treps.version}.
 */
public final class TrepsVersion {
    private TrepsVersion() {}

    /** "0.1.0-SNAPSHOT", or "unknown" when neither the manifest nor the property says. Never null. */
    public static String number() {
        String fromJar = TrepsVersion.class.getPackage().getImplementationVersion();
        if (fromJar != null && !fromJar.isBlank()) return fromJar;
        String fromBuild = System.getProperty("treps.version");
        return fromBuild != null && !fromBuild.isBlank() ? fromBuild : "unknown";
    }

    /** "TRePS 0.1.0-SNAPSHOT": what --version prints and the About box shows. */
    public static String line() {
        return "TRePS " + number();
    }
}
