package org.treps.rti;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import javax.imageio.IIOImage;
import javax.imageio.ImageIO;
import javax.imageio.ImageTypeSpecifier;
import javax.imageio.ImageWriteParam;
import javax.imageio.ImageWriter;
import javax.imageio.metadata.IIOMetadata;
import javax.imageio.stream.ImageOutputStream;
import org.w3c.dom.Element;
import org.w3c.dom.NodeList;

/**
 * JPEG for coefficient planes: high quality and NO chroma subsampling. ImageIO's writer subsamples Cb and Cr
 * 2×2 (4:2:0) unless its metadata says otherwise; that is fine for a photo but a coefficient plane carries
 * three unrelated numbers in R, G and B, and halving two of them costs about 15 dB of relighting accuracy.
 */
final class JpegPlanes {
    private static final String FORMAT = "javax_imageio_jpeg_image_1.0";

    private JpegPlanes() {}

    /** Writes {@code image} (RGB) to {@code file} as a 4:4:4 baseline JPEG of {@code quality} (1..100). */
    static void write(BufferedImage image, Path file, int quality) throws IOException {
        ImageWriter writer = ImageIO.getImageWritersByFormatName("jpeg").next();
        try (ImageOutputStream out = ImageIO.createImageOutputStream(file.toFile())) {
            ImageWriteParam param = writer.getDefaultWriteParam();
            param.setCompressionMode(ImageWriteParam.MODE_EXPLICIT);
            param.setCompressionQuality(quality / 100f);
            IIOMetadata metadata = writer.getDefaultImageMetadata(ImageTypeSpecifier.createFromRenderedImage(image), param);
            Element tree = (Element) metadata.getAsTree(FORMAT);
            NodeList components = tree.getElementsByTagName("componentSpec");
            for (int i = 0; i < components.getLength(); i++) {
                Element c = (Element) components.item(i);
                c.setAttribute("HsamplingFactor", "1");
                c.setAttribute("VsamplingFactor", "1");
            }
            metadata.setFromTree(FORMAT, tree);
            writer.setOutput(out);
            writer.write(null, new IIOImage(image, null, metadata), param);
        } finally {
            writer.dispose();
        }
    }
}
