package org.treps.io.chain;

import java.nio.ByteBuffer;
import java.nio.charset.CharacterCodingException;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.Locale;
import org.treps.model.BadInputException;

/**
 * Turns chain-file bytes into text the XML parser may see. Simple XML parses with the JDK's StAX or DOM,
 * which by default honour DTDs and external entities; a chain file never needs either, so any document
 * type or entity declaration is refused before parsing (XXE, billion laughs). Decoding ourselves as
 * strict UTF-8 means a UTF-16 file cannot hide a DOCTYPE from this scan.
 */
final class SafeXmlText {
    /** Chain files are a few kilobytes; this bounds what a hostile file can make us hold. */
    static final int MAX_BYTES = 1 << 20;

    private SafeXmlText() {}

    static String decode(byte[] bytes, Path source) {
        if (bytes.length > MAX_BYTES)
            throw new BadInputException(source, "chain file is " + bytes.length + " bytes, more than the " + MAX_BYTES + " allowed");
        int start = 0;
        if (bytes.length >= 3 && (bytes[0] & 0xFF) == 0xEF && (bytes[1] & 0xFF) == 0xBB && (bytes[2] & 0xFF) == 0xBF) start = 3;
        else if (bytes.length >= 2 && ((bytes[0] & 0xFF) == 0xFE || (bytes[0] & 0xFF) == 0xFF || bytes[0] == 0 || bytes[1] == 0))
            throw new BadInputException(source, "chain files must be UTF-8 (this looks like UTF-16)");
        String text;
        try {
            text = StandardCharsets.UTF_8.newDecoder()
                    .onMalformedInput(CodingErrorAction.REPORT).onUnmappableCharacter(CodingErrorAction.REPORT)
                    .decode(ByteBuffer.wrap(bytes, start, bytes.length - start)).toString();
        } catch (CharacterCodingException e) {
            throw new BadInputException(source, "chain file is not valid UTF-8 text", e);
        }
        String upper = text.toUpperCase(Locale.ROOT);
        if (upper.contains("<!DOCTYPE"))
            throw new BadInputException(source, "DOCTYPE declarations are not allowed in chain files (they can pull in external entities)");
        if (upper.contains("<!ENTITY"))
            throw new BadInputException(source, "ENTITY declarations are not allowed in chain files");
        if (text.isBlank()) throw new BadInputException(source, "chain file is empty");
        return text;
    }
}
