<?xml version="1.0" encoding="UTF-8"?>
<fgcontrol-setup formatVersion="1" application="FGControl 0.1.0" setupUid="5b0f3a55-6f0e-4c1b-9b9e-000000000001" rootId="1000000" dataRevision="0cc4953f-1eaa-439e-8857-77d829555eb6">
 <object type="FactorGraph" name="sprinkler" id="1000001">
  <section class="FactorGraph">
   <string name="inference">bp[schedule=seq,tol=1e-09,maxiter=10000,damping=0,threads=1,loopy=0]</string>
  </section>
  <object type="VariableNode" name="cloudy" id="1000002">
   <section class="Node">
    <point name="position" x="0" y="0"/>
   </section>
   <section class="VariableNode">
    <int name="states">2</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="VariableNode" name="sprinkler" id="1000003">
   <section class="Node">
    <point name="position" x="-160" y="160"/>
   </section>
   <section class="VariableNode">
    <int name="states">2</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="VariableNode" name="rain" id="1000004">
   <section class="Node">
    <point name="position" x="160" y="160"/>
   </section>
   <section class="VariableNode">
    <int name="states">2</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="VariableNode" name="wetGrass" id="1000005">
   <section class="Node">
    <point name="position" x="0" y="320"/>
   </section>
   <section class="VariableNode">
    <int name="states">2</int>
    <bool name="observed">false</bool>
    <doubles name="evidence">0 1</doubles>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="FactorNode" name="P(cloudy)" id="1000006">
   <section class="Node">
    <point name="position" x="0" y="-90"/>
   </section>
   <section class="FactorNode">
    <int name="connections">1</int>
    <reference name="variable0" id="1000002"/>
    <ints name="shape">2</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="P(sprinkler|cloudy)" id="1000007">
   <section class="Node">
    <point name="position" x="-90" y="80"/>
   </section>
   <section class="FactorNode">
    <int name="connections">2</int>
    <reference name="variable0" id="1000003"/>
    <reference name="variable1" id="1000002"/>
    <ints name="shape">2 2</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="P(rain|cloudy)" id="1000008">
   <section class="Node">
    <point name="position" x="90" y="80"/>
   </section>
   <section class="FactorNode">
    <int name="connections">2</int>
    <reference name="variable0" id="1000004"/>
    <reference name="variable1" id="1000002"/>
    <ints name="shape">2 2</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="P(wet|sprinkler,rain)" id="1000009">
   <section class="Node">
    <point name="position" x="0" y="240"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000005"/>
    <reference name="variable1" id="1000003"/>
    <reference name="variable2" id="1000004"/>
    <ints name="shape">2 2 2</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
 </object>
 <object type="Foo" name="foo" id="1000010">
  <section class="Foo">
   <reference name="factorGraph" id="1000001"/>
   <string name="content">The grass is wet: did it rain?</string>
  </section>
 </object>
 <gui/>
</fgcontrol-setup>
