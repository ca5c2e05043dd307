package org.treps.io;

import java.io.BufferedInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.InputStreamReader;
import java.nio.charset.CharacterCodingException;
import java.nio.charset.CharsetDecoder;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.StandardCharsets;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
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
    private static final int HEAD = 512;
    private static final Pattern ENCODING = Pattern.compile("encoding\\s*=\\s*[\"']([^\"']*)[\"']");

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
        BufferedInputStream buffered = new BufferedInputStream(in, 1 << 16);
        try {
            if (startsAsUtf8(buffered)) {
                // the JDK parser prints "[Fatal Error] ..." on stderr when it decodes a bad UTF-8 byte itself;
                // a strict decoder of ours turns the same problem into an exception and prints nothing
                CharsetDecoder utf8 = StandardCharsets.UTF_8.newDecoder()
                        .onMalformedInput(CodingErrorAction.REPORT).onUnmappableCharacter(CodingErrorAction.REPORT);
                return inputFactory().createXMLStreamReader(new InputStreamReader(buffered, utf8));
            }
        } catch (IOException e) {
            throw new XMLStreamException("cannot read (" + e.getMessage() + ")", e);
        }
        return inputFactory().createXMLStreamReader(buffered);
    }

    /** True (and a UTF-8 byte-order mark skipped) when the document declares UTF-8 or no encoding at all. */
    private static boolean startsAsUtf8(BufferedInputStream in) throws IOException {
        in.mark(HEAD);
        byte[] head = in.readNBytes(HEAD);
        in.reset();
        int start = 0;
        if (head.length >= 3 && (head[0] & 0xFF) == 0xEF && (head[1] & 0xFF) == 0xBB && (head[2] & 0xFF) == 0xBF) start = 3;
        else if (head.length >= 2 && (head[0] == 0 || head[1] == 0 || (head[0] & 0xFF) >= 0xFE)) return false;
        String text = new String(head, start, head.length - start, StandardCharsets.ISO_8859_1);
        if (text.startsWith("<?xml")) {
            int end = text.indexOf("?>");
            Matcher m = ENCODING.matcher(end < 0 ? text : text.substring(0, end));
            if (m.find() && !m.group(1).equalsIgnoreCase("UTF-8") && !m.group(1).equalsIgnoreCase("UTF8")) return false;
        }
        in.skipNBytes(start);
        return true;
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
        // StAX keeps the decoder's exception as its "nested exception", not always as the cause
        for (Throwable c = e; c != null; c = c instanceof XMLStreamException x && x.getNestedException() != null ? x.getNestedException() : c.getCause())
            if (c instanceof CharacterCodingException) return "not valid UTF-8 text (the file declares UTF-8 or no encoding)";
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
