package org.treps.io;

import java.io.InputStream;
import javax.xml.XMLConstants;
import javax.xml.stream.XMLInputFactory;
import javax.xml.stream.XMLStreamException;
import javax.xml.stream.XMLStreamReader;

/**
 * StAX readers that never process a DTD: no external entities (XXE), no entity expansion
 * (billion laughs), no network or file access behind the caller's back. Every XML input of
 * TRePS is read through here. A DOCTYPE still shows up as a {@code DTD} event, which callers
 * treat as an error rather than skip.
 */
public final class SafeXml {
    private SafeXml() {}

    /** A factory configured against XXE and entity expansion; a new one per call (factories are not thread-safe). */
    public static XMLInputFactory inputFactory() {
        XMLInputFactory f = XMLInputFactory.newDefaultFactory();
        f.setProperty(XMLInputFactory.SUPPORT_DTD, false);
        f.setProperty(XMLInputFactory.IS_SUPPORTING_EXTERNAL_ENTITIES, false);
        f.setProperty(XMLInputFactory.IS_NAMESPACE_AWARE, false);
        f.setProperty(XMLInputFactory.IS_COALESCING, false);
        trySet(f, XMLConstants.ACCESS_EXTERNAL_DTD, "");
        trySet(f, XMLConstants.ACCESS_EXTERNAL_SCHEMA, "");
        return f;
    }

    /** A streaming reader over {@code in}; the encoding comes from the XML declaration. */
    public static XMLStreamReader reader(InputStream in) throws XMLStreamException {
        return inputFactory().createXMLStreamReader(in);
    }

    private static void trySet(XMLInputFactory f, String property, Object value) {
        try {
            f.setProperty(property, value);
        } catch (IllegalArgumentException notSupported) {
            // a parser without this property cannot reach external resources through it either
        }
    }

    /** One line from a parser message (the JDK's span several lines and repeat the position). */
    public static String describe(XMLStreamException e) {
        String m = e.getMessage();
        if (m == null) return "malformed XML";
        int at = m.indexOf("Message:");
        if (at >= 0) m = m.substring(at + "Message:".length());
        m = m.replaceAll("\\s+", " ").trim();
        return m.isEmpty() ? "malformed XML" : m;
    }

    /** The 1-based line of a parser error, or -1. */
    public static int line(XMLStreamException e) {
        return e.getLocation() == null ? -1 : e.getLocation().getLineNumber();
    }
}
