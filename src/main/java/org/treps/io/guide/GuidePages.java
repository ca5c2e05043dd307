package org.treps.io.guide;

import java.io.IOException;
import java.io.InputStream;
import java.net.MalformedURLException;
import java.net.URL;
import java.nio.charset.StandardCharsets;
import java.util.Iterator;
import java.util.List;
import java.util.Map;
import javax.imageio.ImageIO;
import javax.imageio.ImageReader;
import javax.imageio.stream.ImageInputStream;
import org.commonmark.ext.gfm.tables.TablesExtension;
import org.commonmark.node.Image;
import org.commonmark.parser.Parser;
import org.commonmark.renderer.html.HtmlRenderer;
import org.treps.model.BadInputException;

/**
 * The docs that travel inside the jar (docs/*.md and the guide's screenshots under docs/images), rendered from
 * CommonMark to HTML for the GUI's help viewer. Links and images stay relative: the viewer resolves them against
 * the page's own URL (a jar: URL when installed), so they work wherever the jar is.
 */
public final class GuidePages {
    /** The user guide's name under docs/. */
    public static final String GUIDE = "user-guide.md";
    /** Screenshots wider than this are shown scaled down to it (the viewer's width, in pixels). */
    static final int MAX_IMAGE_WIDTH = 760;

    private static final List<org.commonmark.Extension> EXTENSIONS = List.of(TablesExtension.create());

    private GuidePages() {}

    /** The class-path URL of docs/{@code name}; a one-line error when this build has no such page. */
    public static URL url(String name) {
        URL url = GuidePages.class.getResource("/docs/" + name);
        if (url == null) throw new BadInputException("docs/" + name + " is not inside this TRePS (a build without its docs?)");
        return url;
    }

    /** The page at {@code page} (a docs/*.md URL) as an HTML document: a title, a small style sheet, the body. */
    public static String html(URL page) {
        String markdown;
        try (InputStream in = page.openStream()) {
            markdown = new String(in.readAllBytes(), StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw new BadInputException("cannot read " + page + " (" + e.getMessage() + ")");
        }
        Parser parser = Parser.builder().extensions(EXTENSIONS).build();
        HtmlRenderer renderer = HtmlRenderer.builder().extensions(EXTENSIONS)
                .attributeProviderFactory(context -> (node, tag, attributes) -> {
                    if (node instanceof Image image) sizeImage(page, image.getDestination(), attributes);
                }).build();
        String body = renderer.render(parser.parse(markdown));
        // Swing's HTML kit knows CSS1 and HTML 3.2: plain rules, no classes
        return "<html><head><base href=\"" + page + "\"><style>"
                + "body { font-family: sans-serif; font-size: 13pt; margin: 12px; }"
                + "code, pre { font-family: monospace; } pre { background: #f2f2f2; padding: 6px; }"
                + "h1 { font-size: 20pt; } h2 { font-size: 16pt; } table { border-collapse: collapse; }"
                + "td, th { border: 1px solid #bbbbbb; padding: 3px; }"
                + "</style></head><body>" + body + "</body></html>";
    }

    /** Width and height for an image wider than the viewer, read from its header (Swing would show it full size). */
    private static void sizeImage(URL page, String destination, Map<String, String> attributes) {
        int[] size = imageSize(page, destination);
        if (size == null || size[0] <= MAX_IMAGE_WIDTH) return;
        attributes.put("width", Integer.toString(MAX_IMAGE_WIDTH));
        attributes.put("height", Integer.toString(Math.round(size[1] * (float) MAX_IMAGE_WIDTH / size[0])));
    }

    /** {width, height} of the image {@code destination} names relative to {@code page}; null when it cannot be read. */
    static int[] imageSize(URL page, String destination) {
        try (InputStream in = new URL(page, destination).openStream(); ImageInputStream iis = ImageIO.createImageInputStream(in)) {
            Iterator<ImageReader> readers = iis == null ? null : ImageIO.getImageReaders(iis);
            if (readers == null || !readers.hasNext()) return null;
            ImageReader reader = readers.next();
            try {
                reader.setInput(iis, true, true);
                return new int[] {reader.getWidth(0), reader.getHeight(0)};
            } finally {
                reader.dispose();
            }
        } catch (MalformedURLException e) {
            return null;
        } catch (IOException e) {
            return null;   // a missing screenshot shows as Swing's broken-image box; the page still reads
        }
    }
}
