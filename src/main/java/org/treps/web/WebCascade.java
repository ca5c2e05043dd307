package org.treps.web;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import javax.xml.stream.XMLStreamConstants;
import javax.xml.stream.XMLStreamException;
import javax.xml.stream.XMLStreamReader;
import org.treps.io.SafeXml;

/**
 * The Viola-Jones face cascade the desktop tracker ships (cascades/haarcascade_frontalface_default.xml, Intel's licence,
 * kept with it in the page), as the compact JSON the page's own detector (camera.js) reads: per stage its threshold and
 * stumps [feature, threshold, left leaf, right leaf]; per feature its rectangles [x, y, w, h, weight].
 */
final class WebCascade {
    static final String FILE = "haarcascade_frontalface_default.xml";

    private WebCascade() {}

    /** The licence comment at the head of the XML, which travels with the data. */
    static String licence() {
        String xml = text();
        int a = xml.indexOf("<!--"), b = xml.indexOf("-->");
        return a >= 0 && b > a ? xml.substring(a + 4, b).trim() : "";
    }

    static Map<String, Object> json() {
        List<Object> stages = new ArrayList<>(), features = new ArrayList<>();
        int width = 0, height = 0;
        try (InputStream in = WebCascade.class.getResourceAsStream("/cascades/" + FILE)) {
            if (in == null) throw new IllegalStateException("/cascades/" + FILE + " is missing from the classpath");
            XMLStreamReader r = SafeXml.reader(in);
            List<String> path = new ArrayList<>();
            List<Object> stumps = null;
            double stageThreshold = 0;
            String nodes = null;
            while (r.hasNext()) {
                int ev = r.next();
                if (ev == XMLStreamConstants.START_ELEMENT) {
                    path.add(r.getLocalName());
                    String name = r.getLocalName(), in1 = parent(path, 1), in2 = parent(path, 2);
                    if (name.equals("_") && "stages".equals(in1)) stumps = new ArrayList<>();
                    else if (name.equals("width") && "cascade".equals(in1)) width = Integer.parseInt(r.getElementText().trim());
                    else if (name.equals("height") && "cascade".equals(in1)) height = Integer.parseInt(r.getElementText().trim());
                    else if (name.equals("stageThreshold")) stageThreshold = Double.parseDouble(r.getElementText().trim());
                    else if (name.equals("internalNodes")) nodes = r.getElementText().trim();
                    else if (name.equals("leafValues")) {
                        String[] n = nodes.split("\\s+"), leaf = r.getElementText().trim().split("\\s+");
                        if (n.length != 4) throw new IllegalStateException(FILE + ": only stumps (one node a weak classifier) are supported");
                        stumps.add(List.of(Integer.parseInt(n[2]), Double.parseDouble(n[3]), Double.parseDouble(leaf[0]), Double.parseDouble(leaf[1])));
                    } else if (name.equals("rects")) {
                        List<Object> rects = new ArrayList<>();
                        while (r.nextTag() == XMLStreamConstants.START_ELEMENT) {
                            String[] v = r.getElementText().trim().split("\\s+");
                            rects.add(List.of(Integer.parseInt(v[0]), Integer.parseInt(v[1]), Integer.parseInt(v[2]), Integer.parseInt(v[3]),
                                    Double.parseDouble(v[4])));
                        }
                        features.add(rects);
                        path.remove(path.size() - 1);
                    } else if (name.equals("tilted") && "_".equals(in1) && "features".equals(in2)) {
                        throw new IllegalStateException(FILE + ": tilted features are not supported");
                    }
                    if (r.getEventType() == XMLStreamConstants.END_ELEMENT && !name.equals("rects")) path.remove(path.size() - 1);
                } else if (ev == XMLStreamConstants.END_ELEMENT) {
                    String name = r.getLocalName();
                    if (name.equals("_") && "stages".equals(parent(path, 1)) && stumps != null) {
                        Map<String, Object> stage = new LinkedHashMap<>();
                        stage.put("threshold", stageThreshold);
                        stage.put("stumps", stumps);
                        stages.add(stage);
                        stumps = null;
                    }
                    path.remove(path.size() - 1);
                }
            }
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        } catch (XMLStreamException e) {
            throw new IllegalStateException(FILE + ": " + e.getMessage(), e);
        }
        Map<String, Object> out = new LinkedHashMap<>();
        out.put("width", width);
        out.put("height", height);
        out.put("stages", stages);
        out.put("features", features);
        return out;
    }

    private static String parent(List<String> path, int up) { return path.size() > up ? path.get(path.size() - 1 - up) : null; }

    private static String text() {
        try (InputStream in = WebCascade.class.getResourceAsStream("/cascades/" + FILE)) {
            return new String(in.readAllBytes(), StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
