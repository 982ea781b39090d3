<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE cables SYSTEM "../../../../templates/cables.dtd">

<cables default_cable_set="original">
  <cable_set id="original">
    <cable_ideal name="cable 1" attachment_reference="joint">
      <properties>
        <force_min>120000</force_min>
        <force_max>1200000</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>259.8076 150.0 270.0</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>3.25 5.6292 0.0</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="cable 2" attachment_reference="joint">
      <properties>
        <force_min>120000</force_min>
        <force_max>1200000</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>0.0 300.0 270.0</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>3.25 5.6292 0.0</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="cable 3" attachment_reference="joint">
      <properties>
        <force_min>120000</force_min>
        <force_max>1200000</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>-259.8076 150.0 270.0</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>-6.5 0.0 0.0</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="cable 4" attachment_reference="joint">
      <properties>
        <force_min>120000</force_min>
        <force_max>1200000</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>-259.8076 -150.0 270.0</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>-6.5 0.0 0.0</location>
        </attachment>
      </attachments>
    </cable_ideal>
	<cable_ideal name="cable 5" attachment_reference="joint">
      <properties>
        <force_min>120000</force_min>
        <force_max>1200000</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>0.0 -300.0 270.0</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>3.25 -5.6292 0.0</location>
        </attachment>
      </attachments>
    </cable_ideal>
	<cable_ideal name="cable 6" attachment_reference="joint">
      <properties>
        <force_min>120000</force_min>
        <force_max>1200000</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>259.8076 -150.0 270.0</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>3.25 -5.6292 0.0</location>
        </attachment>
      </attachments>
    </cable_ideal>
  </cable_set>
</cables>
