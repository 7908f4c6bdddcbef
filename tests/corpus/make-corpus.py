#!/usr/bin/env python3
"""Writes the bad-input corpus files (tests/corpus/<reader>/...). Run once; the files are
committed, and cases.txt (hand-written) says how each one is read and what it must say."""
import gzip, os

here = os.path.dirname(os.path.abspath(__file__))
def put(path, data):
    full = os.path.join(here, path)
    os.makedirs(os.path.dirname(full), exist_ok=True)
    with open(full, 'wb') as f:
        f.write(data if isinstance(data, bytes) else data.encode())

RGX_HEAD = '<?xml version="1.0" encoding="UTF-8"?>\n<routegraph version="1">\n'
def rgx(nodes='<node id="a" x="0" y="0"/><node id="b" x="10" y="0"/>', corridors='<corridor id="c" from="a" to="b"/>'):
    return RGX_HEAD + f'  <nodes>{nodes}</nodes>\n  <corridors>{corridors}</corridors>\n</routegraph>\n'

# native XML
put('native/empty.rgx', '')
put('native/binary.rgx', b'\x00\x01\x02PK\x03\x04' * 10)
put('native/truncated.rgx', rgx()[:80])
put('native/mismatched-tag.rgx', RGX_HEAD + '  <nodes><node id="a" x="0" y="0"/></corridors>\n</routegraph>\n')
put('native/unclosed-quote.rgx', RGX_HEAD + '  <nodes><node id="a x="0" y="0"/></nodes>\n</routegraph>\n')
put('native/too-deep.rgx', RGX_HEAD + '<x>' * 200 + '</x>' * 200 + '</routegraph>\n')
put('native/not-routegraph.rgx', '<?xml version="1.0"?>\n<svg xmlns="http://www.w3.org/2000/svg"/>\n')
put('native/version-2.rgx', rgx().replace('version="1"', 'version="2"'))
put('native/unknown-element.rgx', rgx(nodes='<node id="a" x="0" y="0"/><knot id="b"/>'))
put('native/number-is-text.rgx', rgx(nodes='<node id="a" x="zero" y="0"/><node id="b" x="10" y="0"/>'))
put('native/nan-position.rgx', rgx(nodes='<node id="a" x="nan" y="0"/><node id="b" x="10" y="0"/>'))
put('native/inf-width.rgx', rgx(corridors='<corridor id="c" from="a" to="b" width="inf"/>'))
put('native/second-root.rgx', rgx() + '<routegraph version="1"/>\n')
put('native/missing-id.rgx', rgx(nodes='<node x="0" y="0"/><node id="b" x="10" y="0"/>'))

# graph GeoJSON (convert reads it)
GJ = '{"type":"FeatureCollection","origin":{"lat":53.1,"lon":8.85},"features":[%s]}\n'
NODE = '{"type":"Feature","properties":{"kind":"node","id":"a"},"geometry":{"type":"Point","coordinates":[%s,53.1]}}'
put('graph-geojson/number-overflow.geojson', GJ % (NODE % '1e400'))
put('graph-geojson/junk-after-json.geojson', (GJ % (NODE % '8.85')).encode() + b'\x00\xff\xfe junk \x00')
put('graph-geojson/text-after-json.geojson', (GJ % (NODE % '8.85')) + 'trailing words\n')
put('graph-geojson/not-a-collection.geojson', '{"type":"Feature"}\n')
put('graph-geojson/empty.geojson', '\n')
put('graph-geojson/truncated.geojson', (GJ % (NODE % '8.85'))[:70])

# GeoJSON lines (import geojson)
LINE = '{"type":"Feature","properties":{"id":"a"},"geometry":{"type":"LineString","coordinates":[[8.85,53.10],[%s,53.10]]}}'
FC = '{"type":"FeatureCollection","features":[%s]}\n'
put('geojson-lines/number-overflow.geojson', FC % (LINE % '8.852e400'))
put('geojson-lines/junk-after-json.geojson', (FC % (LINE % '8.852')).encode() + b'\x00\x00binary\x01')
put('geojson-lines/no-features.geojson', '{"type":"FeatureCollection"}\n')
put('geojson-lines/no-lines.geojson', FC % '')
put('geojson-lines/coordinates-are-text.geojson', FC % (LINE % '"east"'))
put('geojson-lines/truncated.geojson', (FC % (LINE % '8.852'))[:60])

# OSM XML (plain and gzip)
def osm(body):
    return '<?xml version="1.0" encoding="UTF-8"?>\n<osm version="0.6">\n' + body + '</osm>\n'
NODES = '<node id="1" lat="53.1" lon="8.85"/>\n<node id="2" lat="53.1" lon="8.852"/>\n'
WAY = '<way id="10"><nd ref="1"/><nd ref="2"/><tag k="highway" v="footway"/></way>\n'
put('osm/truncated.osm', osm(NODES + WAY)[:120])
put('osm/latitude-out-of-range.osm', osm(NODES.replace('lat="53.1" lon="8.852"', 'lat="91" lon="8.852"') + WAY))
put('osm/latitude-nan.osm', osm(NODES.replace('lat="53.1" lon="8.85"', 'lat="nan" lon="8.85"') + WAY))
put('osm/missing-node.osm', osm(NODES + WAY.replace('ref="2"', 'ref="3"')))
put('osm/no-ways.osm', osm(NODES))
put('osm/unclosed-quote.osm', osm(NODES + WAY.replace('v="footway"', 'v="footway')))
put('osm/too-deep.osm', osm(NODES + '<way id="10">' + '<x>' * 200 + '</x>' * 200 + '</way>\n'))
put('osm/not-osm.osm', '<?xml version="1.0"?>\n<gpx/>\n')
put('osm/corrupt.osm.gz', gzip.compress(osm(NODES + WAY).encode())[:30] + b'\x00' * 20 + gzip.compress(b'x')[30:])
put('osm/truncated.osm.gz', gzip.compress(osm(NODES + WAY).encode())[:-12])

# SVG centre lines (import svg)
def svg(body, scale=True):
    bar = '<line id="scale" x1="0" y1="95" x2="100" y2="95" data-length-m="50" data-centreline="false"/>' if scale else ''
    return '<svg xmlns="http://www.w3.org/2000/svg" width="200" height="100">' + bar + body + '</svg>\n'
put('svg/truncated.svg', svg('<path id="hall" d="M 0 40 h 180"/>')[:90])
put('svg/bad-path-data.svg', svg('<path id="hall" d="M 0 40 L x y"/>'))
put('svg/nan-coordinate.svg', svg('<polyline id="wing" points="90,0 nan,40"/>'))
put('svg/no-lines.svg', svg(''))
put('svg/too-deep.svg', svg('<g>' * 200 + '<path d="M 0 40 h 180"/>' + '</g>' * 200))
put('svg/no-scale.svg', svg('<path id="hall" d="M 0 40 h 180"/>', scale=False))
put('svg/huge-coordinate.svg', svg('<path id="hall" d="M 0 40 h 1e300"/>'))

# SVG wall plans (import walls)
WALLS = ('<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 2200 1400">'
         '<rect id="outline" data-role="boundary" x="0" y="0" width="2000" height="1000"/>'
         '<line id="scale-bar" data-role="ignore" data-length-m="5" x1="0" y1="1150" x2="500" y2="1150"/>%s</svg>\n')
put('walls/truncated.svg', (WALLS % '')[:100])
put('walls/huge-plan.svg', (WALLS % '').replace('width="2000" height="1000"', 'width="2e9" height="1e9"'))

# IndoorGML
GML_HEAD = ('<?xml version="1.0"?>\n<IndoorFeatures xmlns:gml="http://www.opengis.net/gml/3.2" '
            'xmlns:xlink="http://www.w3.org/1999/xlink" xmlns="http://www.opengis.net/indoorgml/1.0/core">\n'
            '<multiLayeredGraph><MultiLayeredGraph gml:id="MG"><spaceLayers><spaceLayerMember><SpaceLayer gml:id="L">\n')
GML_TAIL = '</SpaceLayer></spaceLayerMember></spaceLayers></MultiLayeredGraph></multiLayeredGraph>\n</IndoorFeatures>\n'
def state(i, pos):
    return f'<stateMember><State gml:id="{i}"><geometry><gml:Point><gml:pos>{pos}</gml:pos></gml:Point></geometry></State></stateMember>\n'
def gml(a='0 0 0', b='20 0 0', edge=True):
    e = ('<edges gml:id="E"><transitionMember><Transition gml:id="AB"><connects xlink:href="#A"/><connects xlink:href="#B"/>'
         '</Transition></transitionMember></edges>\n') if edge else ''
    return GML_HEAD + '<nodes gml:id="N">\n' + state('A', a) + state('B', b) + '</nodes>\n' + e + GML_TAIL
# Fuzz finding (fuzz_indoorgml): a document without any element made the reader bind a null root.
put('indoorgml/no-root-element.gml', '<?xml version="1.0" encoding="UTF-8"?>\n<!-- no element at all -->\n')
put('indoorgml/truncated.gml', gml()[:300])
put('indoorgml/not-indoorgml.gml', '<?xml version="1.0"?>\n<CityModel/>\n')
put('indoorgml/position-is-text.gml', gml(b='twenty 0 0'))
put('indoorgml/position-nan.gml', gml(b='nan 0 0'))
put('indoorgml/unknown-state.gml', gml().replace('xlink:href="#B"', 'xlink:href="#Z"'))

# map YAML and PGM (import occupancy)
def pgm_p5(w, h, body=b''):
    return f'P5\n{w} {h}\n255\n'.encode() + body
YAML = 'image: %s\nresolution: %s\norigin: [0.0, 0.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n'
put('occupancy/image-is-a-directory.yaml', YAML % ('.', '0.05'))
put('occupancy/huge-header.yaml', YAML % ('huge-header.pgm', '0.05'))
put('occupancy/huge-header.pgm', pgm_p5(20000, 20000, b'\xfe' * 1000))
put('occupancy/short-body.yaml', YAML % ('short-body.pgm', '0.05'))
put('occupancy/short-body.pgm', pgm_p5(5000, 5000, b'\xfe' * 1000))
put('occupancy/above-cell-limit.yaml', YAML % ('above-cell-limit.pgm', '0.05'))
put('occupancy/above-cell-limit.pgm', pgm_p5(100000, 100000, b'\xfe' * 1000))
put('occupancy/ascii-huge-header.yaml', YAML % ('ascii-huge-header.pgm', '0.05'))
put('occupancy/ascii-huge-header.pgm', b'P2\n20000 20000\n255\n' + b'254 ' * 250)
put('occupancy/bad-magic.yaml', YAML % ('bad-magic.pgm', '0.05'))
put('occupancy/bad-magic.pgm', b'P6\n2 2\n255\n' + b'\xfe' * 12)
put('occupancy/above-maxval.yaml', YAML % ('above-maxval.pgm', '0.05'))
put('occupancy/above-maxval.pgm', b'P2\n2 2\n100\n254 254 254 254\n')
put('occupancy/missing-key.yaml', 'image: x.pgm\norigin: [0.0, 0.0, 0.0]\n')
put('occupancy/negative-resolution.yaml', YAML % ('bad-magic.pgm', '-0.05'))
put('occupancy/nan-resolution.yaml', YAML % ('bad-magic.pgm', 'nan'))
put('occupancy/missing-image.yaml', YAML % ('no-such-image.pgm', '0.05'))

# CARMEN logs and CSV drives (import trajectory)
ODOM = 'ODOM {x} 0.0 0.0 0.0 0.0 0.0 {t} host {t}\n'
def odoms(n=5):
    return ''.join(ODOM.format(x=0.5 * i, t=100 + i) for i in range(n))
put('carmen/flaser-huge-count.log', odoms() + 'FLASER 2500000 1.0 1.0 0 0 0 0 0 0 105 host 105\n')
put('carmen/pose-1e308.log', odoms() + ODOM.format(x='1e308', t=106))
put('carmen/negative-range.log', odoms() + 'FLASER 3 1.0 -2.0 1.0 3 0 0 3 0 0 105 host 105\n')
put('carmen/nan-field.log', odoms() + ODOM.format(x='nan', t=106))
put('carmen/not-carmen.log', 'hello world\n')
put('carmen/odom-fields.log', odoms() + 'ODOM 1 2 3\n')
put('carmen/heading-1e300.log', odoms() + 'ODOM 3.0 0.0 1e300 0.0 0.0 0.0 106 host 106\n')
put('carmen/binary.log', b'\x00\x01\x02\x03' * 50)
put('carmen/corrupt.log.gz', gzip.compress(odoms().encode())[:25] + b'\xff' * 25)
# Time going back by more than the 1 s of clock jitter allowed (issue #16): an ODOM line, and a
# FLASER line (the scan's own ODOM pose after it would take the scan's time).
put('carmen/time-backwards.log', odoms() + ODOM.format(x=3.0, t=102.5))
put('carmen/flaser-time-backwards.log', odoms() + 'FLASER 3 1.0 2.0 1.0 3 0 0 3 0 0 90 host 90\n')
CSV = 't,x,y,theta,left,right\n'
put('csv/time-backwards.csv', CSV + '0,0,0,0,1,1\n1,1,0,0,1,1\n0.5,2,0,0,1,1\n')
put('csv/field-is-text.csv', CSV + '0,0,0,0,1,1\n1,one,0,0,1,1\n')
put('csv/pose-1e308.csv', CSV + '0,0,0,0,1,1\n1,1e308,0,0,1,1\n')
put('csv/negative-range.csv', CSV + '0,0,0,0,1,1\n1,1,0,0,-1,1\n')
put('csv/wrong-field-count.csv', CSV + '0,0,0,0,1\n')
put('csv/inf-time.csv', CSV + '0,0,0,0,1,1\ninf,1,0,0,1,1\n')
