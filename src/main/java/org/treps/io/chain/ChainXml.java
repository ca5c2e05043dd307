package org.treps.io.chain;

import java.util.ArrayList;
import java.util.List;
import org.simpleframework.xml.Attribute;
import org.simpleframework.xml.ElementList;
import org.simpleframework.xml.Root;

/**
 * The chain file's shape for Simple XML. Everything is optional here so that {@link ChainFiles} can say
 * exactly what is missing instead of Simple's generic messages.
 */
@Root(name = "chain")
final class ChainXml {
    @Attribute(name = "version", required = false) Integer version;
    @Attribute(name = "strokeAlpha", required = false) String strokeAlpha;
    @ElementList(name = "strokes", entry = "filter", required = false) List<FilterXml> strokes;
    @ElementList(name = "texture", entry = "filter", required = false) List<FilterXml> texture;

    ChainXml() {}

    @Root(name = "filter")
    static final class FilterXml {
        @Attribute(name = "name", required = false) String name;
        /** Absent means switched on; only a switched-off filter is written with {@code enabled="false"}. */
        @Attribute(name = "enabled", required = false) String enabled;
        @ElementList(inline = true, entry = "param", required = false) List<ParamXml> params = new ArrayList<>();

        FilterXml() {}

        FilterXml(String name) {
            this.name = name;
        }
    }

    @Root(name = "param")
    static final class ParamXml {
        @Attribute(name = "name", required = false) String name;
        @Attribute(name = "value", required = false) String value;

        ParamXml() {}

        ParamXml(String name, String value) {
            this.name = name;
            this.value = value;
        }
    }
}
