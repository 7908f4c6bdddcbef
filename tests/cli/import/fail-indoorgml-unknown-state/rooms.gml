<?xml version="1.0"?>
<IndoorFeatures xmlns:gml="http://www.opengis.net/gml/3.2" xmlns:xlink="http://www.w3.org/1999/xlink" xmlns="http://www.opengis.net/indoorgml/1.0/core">
<multiLayeredGraph><MultiLayeredGraph gml:id="MG"><spaceLayers><spaceLayerMember><SpaceLayer gml:id="L">
<nodes gml:id="N">
<stateMember><State gml:id="A"><gml:name>Hall</gml:name><geometry><gml:Point><gml:pos>0 0 0</gml:pos></gml:Point></geometry></State></stateMember>
<stateMember><State gml:id="B"><gml:name>Office</gml:name><geometry><gml:Point><gml:pos>20 0 0</gml:pos></gml:Point></geometry></State></stateMember>
<stateMember><State gml:id="C"><gml:name>Kitchen</gml:name><geometry><gml:Point><gml:pos>20 15 0</gml:pos></gml:Point></geometry></State></stateMember>
<stateMember><State gml:id="D"><gml:name>Lab</gml:name><geometry><gml:Point><gml:pos>0 15 0</gml:pos></gml:Point></geometry></State></stateMember>
</nodes>
<edges gml:id="E">
<transitionMember><Transition gml:id="AB"><weight>1</weight><connects xlink:href="#A"/><connects xlink:href="#B"/><geometry><gml:LineString><gml:pos>0 0 0</gml:pos><gml:pos>20 0 0</gml:pos></gml:LineString></geometry></Transition></transitionMember>
<transitionMember><Transition gml:id="BA"><weight>1</weight><connects xlink:href="#B"/><connects xlink:href="#A"/><geometry><gml:LineString><gml:pos>20 0 0</gml:pos><gml:pos>0 0 0</gml:pos></gml:LineString></geometry></Transition></transitionMember>
<transitionMember><Transition gml:id="BC"><weight>1</weight><connects xlink:href="#B"/><connects xlink:href="#C"/><geometry><gml:LineString><gml:pos>20 0 0</gml:pos><gml:pos>20 15 0</gml:pos></gml:LineString></geometry></Transition></transitionMember>
<transitionMember><Transition gml:id="AD"><weight>1</weight><connects xlink:href="#A"/><connects xlink:href="#D"/><geometry><gml:LineString><gml:pos>0 0 0</gml:pos><gml:pos>0 15 0</gml:pos></gml:LineString></geometry></Transition></transitionMember>
<transitionMember><Transition gml:id="CX"><weight>1</weight><connects xlink:href="#C"/><connects xlink:href="#X"/><geometry><gml:LineString><gml:pos>20 15 0</gml:pos><gml:pos>30 15 0</gml:pos></gml:LineString></geometry></Transition></transitionMember>
</edges></SpaceLayer></spaceLayerMember></spaceLayers></MultiLayeredGraph></multiLayeredGraph>
</IndoorFeatures>
