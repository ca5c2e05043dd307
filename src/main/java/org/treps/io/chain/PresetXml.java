package org.treps.io.chain;

import java.io.ByteArrayInputStream;
import java.util.ArrayList;
import java.util.List;
import javax.xml.stream.XMLStreamConstants;
import javax.xml.stream.XMLStreamException;
import javax.xml.stream.XMLStreamReader;
import org.treps.io.SafeXml;

/**
 * Reads the bundled preset chains into the same {@link ChainXml} shape Simple XML fills, with the JDK's
 * StAX parser. A `build` with a preset then loads no Simple XML class: its jar is Java 5 class files,
 * which the launcher's AOT cache cannot hold, and loading and verifying it cost ~0.15 s of CPU a run
 * (docs/decisions/presets-read-with-stax.md). User chain files are still read by Simple XML in
 * {@link ChainFiles}; both go through the same checks ({@link ChainFiles#toChain}).
 *
 * <p>The presets are ours, so this reader knows exactly the elements and attributes a chain file has and
 * refuses anything else as a build error; PresetXmlTest holds it to Simple XML's result for every preset
 * and for every chain {@link ChainFiles} writes.
 */
final class PresetXml {
    private PresetXml() {}

    static ChainXml read(byte[] bytes, String resource) {
        try {
            XMLStreamReader xml = SafeXml.reader(new ByteArrayInputStream(bytes));
            try {
                return chain(xml, resource);
            } finally {
                xml.close();
            }
        } catch (XMLStreamException e) {
            throw new IllegalStateException("preset " + resource + " is not well-formed: " + e.getMessage(), e);
        }
    }

    private static ChainXml chain(XMLStreamReader xml, String resource) throws XMLStreamException {
        ChainXml chain = new ChainXml();
        expectStart(xml, "chain", resource);
        for (int i = 0; i < xml.getAttributeCount(); i++) {
            String value = xml.getAttributeValue(i);
            switch (xml.getAttributeLocalName(i)) {
                case "version" -> chain.version = Integer.valueOf(value.trim());
                case "strokeAlpha" -> chain.strokeAlpha = value;
                default -> throw unknown(xml, resource, "attribute " + xml.getAttributeLocalName(i) + " of <chain>");
            }
        }
        while (nextTag(xml) == XMLStreamConstants.START_ELEMENT) {
            switch (xml.getLocalName()) {
                case "strokes" -> chain.strokes = filters(xml, resource);
                case "texture" -> chain.texture = filters(xml, resource);
                default -> throw unknown(xml, resource, "element <" + xml.getLocalName() + ">");
            }
        }
        return chain;
    }

    /** The {@code <filter>} children of the section whose start tag {@code xml} is on, up to its end tag. */
    private static List<ChainXml.FilterXml> filters(XMLStreamReader xml, String resource) throws XMLStreamException {
        List<ChainXml.FilterXml> out = new ArrayList<>();
        while (nextTag(xml) == XMLStreamConstants.START_ELEMENT) {
            if (!xml.getLocalName().equals("filter")) throw unknown(xml, resource, "element <" + xml.getLocalName() + ">");
            ChainXml.FilterXml filter = new ChainXml.FilterXml();
            for (int i = 0; i < xml.getAttributeCount(); i++) {
                switch (xml.getAttributeLocalName(i)) {
                    case "name" -> filter.name = xml.getAttributeValue(i);
                    case "enabled" -> filter.enabled = xml.getAttributeValue(i);
                    default -> throw unknown(xml, resource, "attribute " + xml.getAttributeLocalName(i) + " of <filter>");
                }
            }
            while (nextTag(xml) == XMLStreamConstants.START_ELEMENT) {
                if (!xml.getLocalName().equals("param")) throw unknown(xml, resource, "element <" + xml.getLocalName() + ">");
                ChainXml.ParamXml param = new ChainXml.ParamXml();
                for (int i = 0; i < xml.getAttributeCount(); i++) {
                    switch (xml.getAttributeLocalName(i)) {
                        case "name" -> param.name = xml.getAttributeValue(i);
                        case "value" -> param.value = xml.getAttributeValue(i);
                        default -> throw unknown(xml, resource, "attribute " + xml.getAttributeLocalName(i) + " of <param>");
                    }
                }
                if (nextTag(xml) != XMLStreamConstants.END_ELEMENT) throw unknown(xml, resource, "content inside <param>");
                filter.params.add(param);
            }
            out.add(filter);
        }
        return out;
    }

    private static void expectStart(XMLStreamReader xml, String name, String resource) throws XMLStreamException {
        if (nextTag(xml) != XMLStreamConstants.START_ELEMENT || !xml.getLocalName().equals(name))
            throw unknown(xml, resource, "start (no <" + name + "> root)");
    }

    /** The next start or end tag, past white space and comments; text or a DTD is an error. */
    private static int nextTag(XMLStreamReader xml) throws XMLStreamException {
        while (xml.hasNext()) {
            int event = xml.next();
            switch (event) {
                case XMLStreamConstants.START_ELEMENT, XMLStreamConstants.END_ELEMENT -> { return event; }
                case XMLStreamConstants.COMMENT, XMLStreamConstants.SPACE, XMLStreamConstants.PROCESSING_INSTRUCTION,
                        XMLStreamConstants.START_DOCUMENT -> { }
                case XMLStreamConstants.CHARACTERS -> {
                    if (!xml.isWhiteSpace()) throw new XMLStreamException("text where a tag belongs, line " + xml.getLocation().getLineNumber());
                }
                case XMLStreamConstants.END_DOCUMENT -> { return event; }
                default -> throw new XMLStreamException("unexpected XML event " + event + ", line " + xml.getLocation().getLineNumber());
            }
        }
        return XMLStreamConstants.END_DOCUMENT;
    }

    private static IllegalStateException unknown(XMLStreamReader xml, String resource, String what) {
        return new IllegalStateException("preset " + resource + ": the preset reader does not know the " + what + " at line "
                + xml.getLocation().getLineNumber() + "; read it with ChainFiles (Simple XML) or teach PresetXml");
    }
}
